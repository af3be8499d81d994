#ifndef meshfrac_material_material_parameters_h
#define meshfrac_material_material_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace meshfrac
{
  namespace Material
  {
    /**
     * Subsection Material: the bulk constitutive model and its constants
     * (physics.md section 3; defaults are Al 6061-T6).
     */
    struct MaterialParameters
    {
      /// "elastic" or "Zhou viscoplastic".
      std::string model = "Zhou viscoplastic";
      double      youngs_modulus  = 69e9;
      double      poissons_ratio  = 0.33;
      double      density         = 2719;
      double      yield_stress    = 275e6;

      /// Declare subsection Material in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Material
} // namespace meshfrac

#endif
