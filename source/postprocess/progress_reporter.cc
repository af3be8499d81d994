#include <cmath>
#include <cstdio>
#include <limits>
#include <meshfrac/postprocess/progress_reporter.h>

namespace meshfrac
{
  namespace Postprocess
  {
    ProgressReporter::ProgressReporter(std::ostream &out,
                                       const bool    active,
                                       const double  end_time,
                                       const double  interval)
      : out(out)
      , active(active)
      , end_time(end_time)
      , interval(interval)
      , start(Clock::now())
      , last(start)
      , first_time(std::numeric_limits<double>::quiet_NaN())
    {
    }



    double
    ProgressReporter::elapsed() const
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }



    void
    ProgressReporter::report(const unsigned int step,
                             const double       time,
                             const double       time_step,
                             const double       energy_error,
                             const bool         force)
    {
      const auto now = Clock::now();
      if (std::isnan(first_time))
        first_time = time;
      if (!active ||
          (!force &&
           std::chrono::duration<double>(now - last).count() < interval))
        return;
      last              = now;
      const double wall = elapsed();
      const double eta =
        time > first_time ? wall * (end_time - time) / (time - first_time) : 0.;
      const double done = end_time > 0 ? 100 * time / end_time : 100.;
      char         line[256];
      std::snprintf(
        line,
        sizeof(line),
        "step %8u  t = %.4e s (%5.1f%%)  dt = %.3e s  wall %8.1f s  ETA %8.1f s"
        "  energy error %.2e\n",
        step,
        time,
        done,
        time_step,
        wall,
        eta,
        energy_error);
      out << line << std::flush;
    }
  } // namespace Postprocess
} // namespace meshfrac
