#include <csignal>
#include <meshfrac/core/stop_signal.h>

namespace meshfrac
{
  namespace
  {
    volatile std::sig_atomic_t signal_received = 0;

    using Handler         = void (*)(int);
    Handler previous_term = SIG_DFL, previous_int = SIG_DFL;

    extern "C" void
    record_signal(const int signal)
    {
      if (signal_received != 0)
        {
          // The second signal: stop now.
          std::signal(signal, SIG_DFL);
          std::raise(signal);
          return;
        }
      signal_received = signal;
    }
  } // namespace



  StopSignal::StopSignal()
  {
    signal_received = 0;
    previous_term   = std::signal(SIGTERM, record_signal);
    previous_int    = std::signal(SIGINT, record_signal);
  }



  StopSignal::~StopSignal()
  {
    std::signal(SIGTERM, previous_term);
    std::signal(SIGINT, previous_int);
  }



  int
  StopSignal::received()
  {
    return signal_received;
  }



  std::string
  StopSignal::name(const int signal)
  {
    return signal == SIGTERM ? "SIGTERM" :
           signal == SIGINT  ? "SIGINT" :
                               "signal " + std::to_string(signal);
  }
} // namespace meshfrac
