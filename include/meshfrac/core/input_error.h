#ifndef meshfrac_core_input_error_h
#define meshfrac_core_input_error_h

#include <stdexcept>
#include <string>

namespace meshfrac
{
  /**
   * An error in what the user gave the program: a parameter entry, a file, a
   * command-line argument. The message is one line that names the entry at
   * fault (e.g. "Geometry/Notch depth = 0.001 must be smaller than
   * Geometry/Wall thickness = 0.00089"). The program entry point prints it as
   * "NAME: error: MESSAGE" and exits with a non-zero status.
   */
  class InputError : public std::runtime_error
  {
  public:
    /// An error with the one-line @p message.
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {
    }
  };

  /**
   * Throw an InputError with @p message unless @p condition holds.
   */
  inline void
  require_input(const bool condition, const std::string &message)
  {
    if (!condition)
      throw InputError(message);
  }
} // namespace meshfrac

#endif
