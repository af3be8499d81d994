// The instability guard of the explicit solvers' time loop
// (run_explicit_loop(), doc/theory.md section 1.5), on a run that the input
// cannot ask for: Explicit dynamics/Courant factor is read in (0, 1], so the
// factor 3 is set in C++. The system is the six independent oscillators of
// central_difference_oscillators (tests/time_integration/oscillators.h),
// whose stable_time_step() is the exact limit 2 / omega_max: at three times
// it the amplification of the stiffest oscillator per step is
// |1 - (omega dt)^2 / 2| + sqrt(...) ~ 34, so the energies grow by ~1e30
// over the first 20 steps (still finite) and the balance error is O(1).
//
// Asserted: the loop stops with the integrator's diagnostic at the first
// checked step (20, CentralDifference::Settings::unchecked_steps), the text
// ending "the run is unstable; reduce the Courant factor"; before the
// diagnostic it writes a final row of statistics.csv and gauges.csv (the
// statistics interval is longer than the run, so step 0 and the final row
// are the only rows) and a final solution output (after the one at t = 0).
// The final row and output are those of step 20, the state at which the
// run stopped (the integrator throws before its observer sees that step;
// the loop writes the integrator's time, step and energies). Run on 1 and 2
// ranks (the oscillators are distributed;
// rank 0 writes the files).

#include "explicit_test_tools.h"
#include "tests.h"
#include "time_integration/oscillators.h"

#include <deal.II/base/mpi.h>
#include <meshfrac/time_integration/explicit_loop.h>
#include <regex>
#include <sstream>
#include <stdexcept>

using namespace meshfrac::TimeIntegration;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  meshfrac_test::Oscillators system(6);
  const double               dt = 3 * system.stable_time_step();
  ExplicitLoopSettings       settings;
  settings.end_time                     = 100 * dt;
  settings.dynamics.courant_factor      = 3;
  settings.dynamics.statistics_interval = settings.end_time;
  settings.dynamics.progress_interval   = 1e9;

  std::vector<double> output_times;
  ExplicitLoopHooks   hooks;
  hooks.write_output = [&](const double time, const DistributedVector &) {
    output_times.push_back(time);
  };

  std::string        message;
  std::ostringstream progress;
  try
    {
      run_explicit_loop(system, settings, ".", hooks, progress);
    }
  catch (const std::runtime_error &e)
    {
      message = e.what();
    }
  MPI_Barrier(MPI_COMM_WORLD);

  // The energies in the message grow from round-off: only the step and
  // the ending are printed.
  std::smatch match;
  const bool  found =
    std::regex_search(message, match, std::regex(" at step ([0-9]+), "));
  const std::string ending = "the run is unstable; reduce the Courant factor";
  const bool        ends =
    message.size() >= ending.size() &&
    message.compare(message.size() - ending.size(), ending.size(), ending) == 0;
  log << "stopped at step " << (found ? match[1].str() : "?") << ", "
      << (ends ? ending : "WITHOUT the diagnostic") << '\n';
  log.check(found && match[1] == "20" && ends,
            "the loop stops at step 20 with the instability diagnostic");

  // statistics.csv: time (column 0), step (column 1).
  const std::vector<std::vector<double>> statistics =
    meshfrac_test::read_csv("statistics.csv");
  const std::vector<double> times = statistics.size() > 1 ?
                                      statistics[0] :
                                      std::vector<double>(),
                            steps = statistics.size() > 1 ?
                                      statistics[1] :
                                      std::vector<double>();
  log << "statistics.csv steps:";
  for (const double step : steps)
    log << ' ' << step;
  log << '\n';
  log.check(steps == std::vector<double>{0, 20},
            "statistics.csv has the rows of step 0 and the final step 20");
  log.check(times.size() == 2 && std::abs(times[1] - 20 * dt) < 1e-8 * dt,
            "the final row is at the time of step 20");
  log.check(meshfrac_test::read_csv("gauges.csv") ==
              std::vector<std::vector<double>>{times},
            "gauges.csv has the same two rows");
  log.check(output_times.size() == 2 && output_times[0] == 0 &&
              std::abs(output_times[1] - 20 * dt) < 1e-8 * dt,
            "a final solution output at the time of step 20");
  return log.status();
}
