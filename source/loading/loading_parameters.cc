#include <meshfrac/loading/loading_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    void
    LoadingParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Loading");
      {
        prm.declare_entry("Model", "Taylor wave",
                          Selection("constant pressure|Taylor wave|pressure table"),
                          "Wall pressure on the inner surface (a follower load): a "
                          "uniform pressure, the closed-form Taylor-Zeldovich detonation "
                          "wave ignited at x = 0, or a p(x, t) table written by "
                          "meshfrac-detonation.");
        prm.declare_entry("Pressure", "0", Double(0),
                          "Constant pressure [Pa] (Model = constant pressure).");
        prm.declare_entry("Ramp time", "0", Double(0),
                          "The constant pressure grows linearly from 0 to its value over "
                          "this time [s]; 0 = suddenly applied.");
      }
      prm.leave_subsection();
    }



    void
    LoadingParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      {
        model     = prm.get("Model");
        pressure  = prm.get_double("Pressure");
        ramp_time = prm.get_double("Ramp time");
      }
      prm.leave_subsection();
    }
  } // namespace Loading
} // namespace meshfrac
