#ifndef meshfrac_material_loading_path_parameters_h
#define meshfrac_material_loading_path_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * Subsection Loading path of meshfrac-material: the homogeneous
     * deformation that the material point driver imposes.
     */
    struct LoadingPathParameters
    {
      /// The kinds of path.
      enum class Type
      {
        /// Axial stretch along e1, the lateral stresses zero.
        uniaxial_stress,
        /// Axial stretch along e1, the lateral stretches one.
        uniaxial_strain,
        /// F = I + gamma e1 (x) e2.
        simple_shear
      };

      /// The kind of path (Loading path/Type).
      Type type = Type::uniaxial_stress;
      /// True strain rate d ln(lambda)/dt, or shear rate d gamma/dt [1/s].
      double strain_rate = 1e-3;
      /// Final true axial strain, or final shear gamma.
      double final_strain = 0.2;
      /// Heating by plastic work (true), or isothermal (false).
      bool adiabatic = false;
      /// Rate of a superposed rigid spin about e3 [rad/s].
      double rotation_rate = 0;
      /// Number of equal time steps.
      unsigned int n_steps = 2000;

      /// Declare subsection Loading path in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Material
} // namespace meshfrac

#endif
