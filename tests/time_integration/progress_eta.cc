// The progress line's estimate of the time left (Postprocess::
// ProgressReporter): it extrapolates the rate since the first report, so
// that a run resumed from a checkpoint at half its end time, a quarter of
// the way further after W wall seconds, has W seconds left - and a fresh run
// a quarter of the way has 3 W. (Measuring from t = 0, the resumed run would
// claim W / 3.) W is at least 0.5 s here, printed to 0.1 s.

#include "tests.h"

#include <chrono>
#include <meshfrac/postprocess/progress_reporter.h>
#include <sstream>
#include <thread>

namespace
{
  /// The wall and ETA fields [s] of a progress line.
  std::pair<double, double>
  wall_and_eta(const std::string &line)
  {
    const auto wall = line.find("wall"), eta = line.find("ETA");
    return {std::stod(line.substr(wall + 4)), std::stod(line.substr(eta + 3))};
  }

  /// The line of a run that starts at @p start and reports at @p time
  /// after 0.5 s, with end time 1.
  std::string
  line_of(const double start, const double time)
  {
    std::ostringstream                      out;
    meshfrac::Postprocess::ProgressReporter progress(out, true, 1., 1e9);
    progress.report(0, start, 1e-3, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    out.str("");
    progress.report(1, time, 1e-3, 0, true);
    return out.str();
  }
} // namespace



int
main()
{
  meshfrac_test::Log log;
  const auto [wall, eta] = wall_and_eta(line_of(0.5, 0.75));
  log.check(wall >= 0.5 && std::abs(eta - wall) <= 0.1 + 1e-9,
            "resumed at 0.5, at 0.75: the time left is the wall time so far");
  const auto [fresh_wall, fresh_eta] = wall_and_eta(line_of(0, 0.25));
  log.check(std::abs(fresh_eta - 3 * fresh_wall) <= 0.2 + 1e-9,
            "fresh, at 0.25: three times the wall time so far");
  return log.status();
}
