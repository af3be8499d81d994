#ifndef meshfrac_fracture_fracture_parameters_h
#define meshfrac_fracture_fracture_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * Subsection Fracture: bond breaking at a critical maximum principal
     * stress (physics.md section 4).
     */
    struct FractureParameters
    {
      bool   enable                 = true;
      double critical_stress_factor = 3.0;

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
