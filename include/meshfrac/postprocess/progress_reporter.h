#ifndef meshfrac_postprocess_progress_reporter_h
#define meshfrac_postprocess_progress_reporter_h

#include <chrono>
#include <ostream>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * Progress lines of a long run: step, simulated time (and the fraction
     * of the end time), time step, wall time, estimated time to the end and
     * the energy balance error - at most one line per interval of wall time,
     * so that the terminal stays readable whatever the step count. The
     * estimate extrapolates the rate since the first report, whose
     * simulated time need not be 0 (a run resumed from a checkpoint).
     */
    class ProgressReporter
    {
    public:
      /**
       * @p active: whether this process prints (rank 0). @p interval: wall
       * seconds between lines.
       */
      ProgressReporter(std::ostream &out,
                       bool          active,
                       double        end_time,
                       double        interval);

      /// Print a line if the interval has passed (or if @p force). Call it
      /// every step from the first on.
      void
      report(unsigned int step,
             double       time,
             double       time_step,
             double       energy_error,
             bool         force = false);

      /// Wall seconds since construction.
      double
      elapsed() const;

    private:
      using Clock = std::chrono::steady_clock;
      std::ostream           &out;
      const bool              active;
      const double            end_time;
      const double            interval;
      const Clock::time_point start;
      Clock::time_point       last;
      /// The simulated time of the first report (NaN before it).
      double first_time;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
