#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/fracture/fracture_parameters.h>

namespace meshfrac
{
  namespace Fracture
  {
    void
    FractureParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Fracture");
      {
        prm.declare_entry(
          "Enable",
          "true",
          Bool(),
          "Break bonds between particles where the criterion is met.");
        prm.declare_entry(
          "Critical stress factor",
          "3.0",
          Double(),
          "Bonds break where the maximum principal stress reaches this "
          "factor times Material/Yield stress (paper: 3).");
      }
      prm.leave_subsection();
    }



    void
    FractureParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Fracture");
      {
        enable                 = prm.get_bool("Enable");
        critical_stress_factor = prm.get_double("Critical stress factor");
      }
      prm.leave_subsection();
      require_input(critical_stress_factor > 0,
                    describe_entry("Fracture/Critical stress factor",
                                   critical_stress_factor) +
                      " must be positive");
    }
  } // namespace Fracture
} // namespace meshfrac
