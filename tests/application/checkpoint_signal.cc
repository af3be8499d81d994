// A graceful stop (doc/verification.md section 14): the meshfrac executable,
// on 1 rank and under `mpirun -np 2` (its ranks), is sent SIGTERM once its crack has
// started (statistics.csv shows crack facets, at about 7 us of the 12 us
// run: the rest of the run leaves a loaded machine time to deliver the
// signal before the run ends). It must finish its step,
// write a checkpoint, say so in one error line and exit with a non-zero
// status; `meshfrac --resume` of its directory must then end normally with
// the same statistics.csv, gauges.csv, crack.pvd, solution.pvd, last crack
// output and summary.json (timings aside) as the run that was not stopped
// (the same comparison as checkpoint_restart).

#include "checkpoint_test_tools.h"

#include <chrono>
#include <csignal>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char **environ;

namespace
{
  namespace fs = std::filesystem;

  /// The command that runs meshfrac on @p ranks ranks with @p arguments.
  std::string
  meshfrac_command(const unsigned int ranks, const std::string &arguments)
  {
    return std::string(ranks > 1 ? "mpirun --oversubscribe -np " +
                                     std::to_string(ranks) + " " :
                                   "") +
           MESHFRAC_BINARY_DIR + "/meshfrac " + arguments;
  }

  /// Start `sh -c "exec COMMAND"`; its process id.
  pid_t
  start(const std::string &command)
  {
    const std::string shell_command = "exec " + command;
    const char *arguments[] = {"sh", "-c", shell_command.c_str(), nullptr};
    pid_t       pid;
    posix_spawn(&pid,
                "/bin/sh",
                nullptr,
                nullptr,
                const_cast<char *const *>(arguments),
                environ);
    return pid;
  }
} // namespace



int
main()
{
  meshfrac_test::Log log;
  const double       end_time = 12e-6, interval = 0;
  for (const unsigned int ranks : {1u, 2u})
    {
      const std::string tag       = std::to_string(ranks);
      const std::string reference = "reference_" + tag,
                        stopped   = "stopped_" + tag;
      log << "# " << ranks << " rank" << (ranks > 1 ? "s" : "") << '\n';
      for (const std::string &directory : {reference, stopped})
        {
          fs::remove_all(directory);
          std::ofstream(directory + ".prm") << meshfrac_test::cracking_tube_prm(
            directory, "stress", end_time, interval);
        }
      log.check(std::system((meshfrac_command(ranks, reference + ".prm") +
                             " > reference.log 2>&1")
                              .c_str()) == 0,
                "the run that is not stopped ends normally");

      // Stop the other one once its crack has started.
      const pid_t pid = start(meshfrac_command(ranks, stopped + ".prm") +
                              " > stopped.log 2> stopped.err");
      const auto  deadline =
        std::chrono::steady_clock::now() + std::chrono::seconds(300);
      while (!(meshfrac_test::statistics_at(stopped, 13, end_time) > 0) &&
             std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      // Under mpirun the ranks themselves get the signal, as a batch system
      // sends it (SLURM's scancel): Open MPI's mpirun passes a SIGTERM on
      // only after odls_base_sigkill_timeout seconds and kills the ranks as
      // many seconds later (1 s by default, less than a loaded machine
      // needs for the checkpoint; the README says so).
      if (ranks == 1 ||
          std::system(("pkill -TERM -P " + std::to_string(pid)).c_str()) != 0)
        kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
      log.check(WIFEXITED(status) && WEXITSTATUS(status) != 0,
                "the stopped run exits with a non-zero status");
      unsigned int error_lines = 0;
      bool         says_how    = false;
      for (const std::string &line : meshfrac_test::file_lines("stopped.err"))
        if (line.rfind("meshfrac: error:", 0) == 0)
          {
            ++error_lines;
            says_how = line.find("stopped by SIGTERM") != std::string::npos &&
                       line.find("checkpoint") != std::string::npos &&
                       line.find("--resume") != std::string::npos;
          }
      log.check(error_lines == 1 && says_how,
                "it prints one line: stopped by SIGTERM, its checkpoint, "
                "how to resume");
      log.check(!fs::exists(stopped + "/summary.json"),
                "it leaves no summary.json (no result)");
      log.check(std::system((meshfrac_command(ranks, "--resume " + stopped) +
                             " > resumed.log 2>&1")
                              .c_str()) == 0,
                "the resumed run ends normally");
      meshfrac_test::same_results(log, reference, stopped);
    }
  return log.status();
}
