#ifndef meshfrac_tests_application_meshfrac_process_h
#define meshfrac_tests_application_meshfrac_process_h

// The meshfrac executable of the build as a separate process, for the tests
// of its exit status and messages (input_errors, input_fuzz).

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace meshfrac_test
{
  /// The content of the file @p name ("" if it cannot be read).
  inline std::string
  read_file(const std::string &name)
  {
    std::ifstream     in(name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /// How a run of the executable ended.
  struct ProcessResult
  {
    /// The exit status, or 128 + the signal that ended the process.
    int status;
    /// The lines written to stderr.
    std::vector<std::string> stderr_lines;
    /// What was written to stdout.
    std::string stdout_text;
  };

  /**
   * Run "@p launcher meshfrac @p argument" (the launcher, e.g.
   * "timeout 20 mpirun -np 2 ", may be empty) in the working directory,
   * with no input, its stdout and stderr in the files stdout.txt and
   * stderr.txt there.
   */
  inline ProcessResult
  run_meshfrac(const std::string &argument, const std::string &launcher = "")
  {
    const std::string command = launcher + MESHFRAC_BINARY_DIR + "/meshfrac " +
                                argument +
                                " > stdout.txt 2> stderr.txt < /dev/null";
    const int     raw = std::system(command.c_str());
    ProcessResult result{WIFEXITED(raw) ? WEXITSTATUS(raw) :
                                          128 + WTERMSIG(raw),
                         {},
                         read_file("stdout.txt")};
    std::istringstream lines(read_file("stderr.txt"));
    for (std::string line; std::getline(lines, line);)
      result.stderr_lines.push_back(line);
    return result;
  }
} // namespace meshfrac_test

#endif
