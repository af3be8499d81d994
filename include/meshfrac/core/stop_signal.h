#ifndef meshfrac_core_stop_signal_h
#define meshfrac_core_stop_signal_h

#include <string>

namespace meshfrac
{
  /**
   * A graceful stop on SIGTERM and SIGINT (a pre-empted or interrupted job):
   * while an object of this class exists, the first of these signals only
   * records that a stop was asked for (the time loop then finishes its step,
   * writes a checkpoint and stops); a second one ends the process at once.
   * The previous handlers come back when the object goes.
   */
  class StopSignal
  {
  public:
    /// Catch SIGTERM and SIGINT.
    StopSignal();

    /// Restore the previous handlers.
    ~StopSignal();

    StopSignal(const StopSignal &) = delete;
    StopSignal &
    operator=(const StopSignal &) = delete;

    /// The signal received (0: none).
    static int
    received();

    /// The name of signal @p signal ("SIGTERM", "SIGINT").
    static std::string
    name(int signal);
  };
} // namespace meshfrac

#endif
