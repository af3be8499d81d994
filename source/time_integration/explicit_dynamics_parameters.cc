#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/time_integration/explicit_dynamics_parameters.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    void
    ExplicitDynamicsParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Explicit dynamics");
      {
        prm.declare_entry(
          "Courant factor",
          "0.5",
          Double(),
          "Time step = Courant factor x (smallest particle spacing, the "
          "shortest edge of a background cell) / (dilatational wave speed), "
          "re-evaluated every step from the material state; in (0, 1]. The "
          "estimate is conservative for the smooth MLS functions (runs were "
          "stable at 1).");
        prm.declare_entry(
          "Energy error limit",
          "0.05",
          Double(0),
          "The run stops with a diagnostic (and a final output) when "
          "|kinetic + internal - external| / (largest energy so far) "
          "exceeds this (checked from step 20 on; the energy_error column "
          "of statistics.csv).");
        prm.declare_entry(
          "Statistics interval",
          "0",
          Double(0),
          "Simulated time [s] between rows of statistics.csv and gauges.csv; "
          "0 writes a row every step.");
        prm.declare_entry(
          "Output interval",
          "0",
          Double(0),
          "Simulated time [s] between solution outputs (solution.pvd); 0 "
          "writes the initial and the final state only.");
        prm.declare_entry("Progress interval",
                          "5",
                          Double(0),
                          "Wall-clock seconds between progress lines.");
        prm.declare_entry(
          "Mass scaling time step",
          "0",
          Double(0),
          "Solver/Method = Mindlin shell only: selective mass scaling. Every "
          "element whose stable step times the Courant factor is below this "
          "time [s] gets its mass raised to reach it (as LS-DYNA's DT2MS < "
          "0), so that a few small elements (the notch strip) do not set the "
          "step of the whole tube; summary.json reports "
          "added_mass_fraction and mass_scaled_elements. 0 keeps the "
          "physical masses.");
      }
      prm.leave_subsection();
    }



    void
    ExplicitDynamicsParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Explicit dynamics");
      {
        courant_factor      = prm.get_double("Courant factor");
        energy_error_limit  = prm.get_double("Energy error limit");
        statistics_interval = prm.get_double("Statistics interval");
        output_interval     = prm.get_double("Output interval");
        progress_interval   = prm.get_double("Progress interval");
        mass_scaling_time_step = prm.get_double("Mass scaling time step");
      }
      prm.leave_subsection();
      require_input(courant_factor > 0 && courant_factor <= 1,
                    describe_entry("Explicit dynamics/Courant factor",
                                   courant_factor) +
                      " must lie in (0, 1] (beyond the stable step estimate "
                      "the run is unstable)");
    }
  } // namespace TimeIntegration
} // namespace meshfrac
