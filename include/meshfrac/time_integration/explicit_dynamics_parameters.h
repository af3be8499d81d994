#ifndef meshfrac_solvers_efg_explicit_parameters_h
#define meshfrac_solvers_efg_explicit_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /**
     * Subsection "Explicit dynamics": the time step and the output
     * intervals of the explicit (central-difference) solvers.
     */
    struct ExplicitDynamicsParameters
    {
      /// dt = Courant factor x min(h) / c_d (doc/theory.md section 1.4), in
      /// (0, 1].
      double courant_factor = 0.5;
      /// The run stops when the relative energy balance error exceeds this.
      double energy_error_limit = 0.05;
      /// Simulated time between rows of statistics.csv and gauges.csv
      /// (0: every step).
      double statistics_interval = 0;
      /// Simulated time between solution outputs (0: first and last only).
      double output_interval = 0;
      /// Wall seconds between progress lines on the terminal.
      double progress_interval = 5;
      /// The Mindlin shell's selective mass scaling: the time step every
      /// element keeps at least [s] (0: physical masses).
      double mass_scaling_time_step = 0;

      /// Declare subsection Explicit dynamics in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm; a Courant factor outside (0, 1] is
      /// an InputError naming the entry.
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
