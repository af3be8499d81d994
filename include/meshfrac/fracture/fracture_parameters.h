#ifndef meshfrac_fracture_fracture_parameters_h
#define meshfrac_fracture_fracture_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * Subsection Fracture: bond breaking where a failure criterion is met
     * (physics.md section 4), with crack facets cutting the shape functions
     * through the visibility criterion.
     */
    struct FractureParameters
    {
      bool enable = true;
      /// "max principal stress" (default), "equivalent plastic strain" or
      /// "stress or plastic strain" (whichever is met first).
      std::string criterion = "max principal stress";
      /// "smoothed" (default) or "quadrature point": the stress of the
      /// max principal stress criterion.
      std::string criterion_stress        = "smoothed";
      double      critical_stress_factor  = 3.0;
      double      critical_plastic_strain = 1.0;
      /// Relative half-width of the uniform scatter of the critical value.
      double critical_value_scatter = 0;
      /// Side of the cubes with one flaw each [m]; 0: every point may
      /// start a crack.
      double flaw_spacing = 0;
      /// Evaluate the criterion every this many steps.
      unsigned int evaluation_interval = 1;
      /// Facet radius over the mean support radius at the failed point.
      double facet_size_factor = 0.5;
      /// Near a facet (this many facet radii) points fail only in its plane.
      double shielding_factor = 4;
      /// Points cut by cracks to below this fraction of their initial
      /// reciprocal condition number are deactivated.
      double conditioning_ratio = 0.1;
      /// G_c of the cohesive force of broken bonds [J/m^2] (0: none).
      double fracture_energy = 0;
      /// Pieces lighter than this fraction of the total mass are no
      /// fragments.
      double fragment_mass_fraction = 1e-3;

      /// Does the criterion read the max principal stress?
      bool
      uses_stress() const
      {
        return criterion != "equivalent plastic strain";
      }

      /// Does the criterion read the equivalent plastic strain?
      bool
      uses_plastic_strain() const
      {
        return criterion != "max principal stress";
      }

      /// Declare subsection Fracture in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
