#ifndef meshfrac_core_program_h
#define meshfrac_core_program_h

#include <deal.II/base/parameter_handler.h>
#include <functional>
#include <string>

namespace meshfrac
{
  /**
   * What `--resume OUTPUT_DIR [--end-time T]` asks for: the output directory
   * of the run to go on with, and (when not empty) a new Solver/End time as
   * given on the command line, to run a finished or stopped run on further.
   */
  struct ResumeRequest
  {
    /// The run's output directory.
    std::string directory;
    /// The new end time [s] as typed; empty to keep the run's own.
    std::string end_time;
  };



  /**
   * What an executable does with its parameters: declare them, and run once
   * they are parsed.
   */
  struct ProgramDescription
  {
    /// The executable's name, used in messages ("NAME: error: ...").
    std::string name;
    /// One sentence for --help.
    std::string purpose;
    /// Declare every entry (with documentation) in the handler.
    std::function<void(dealii::ParameterHandler &)> declare_parameters;
    /// Parse, validate and run. Throws InputError on bad input.
    std::function<void(dealii::ParameterHandler &, const std::string &)> run;
    /// Go on from the newest checkpoint of an output directory, with the
    /// parameters of its parameters.prm (`--resume OUTPUT_DIR [--end-time
    /// T]`); empty for programs without checkpoints.
    std::function<void(dealii::ParameterHandler &, const ResumeRequest &)>
      resume;
  };

  /**
   * The common entry point of all meshfrac executables: initialises MPI,
   * handles `--print-parameters`, `--help` and (for programs with
   * checkpoints) `--resume OUTPUT_DIR [--end-time T]`, reads the parameter file
   * named on the command line and calls ProgramDescription::run. Every error
   * ends as one line "NAME: error: ..." on stderr (printed by rank 0) and a
   * non-zero return value; the function never lets an exception escape.
   */
  int
  run_program(int argc, char **argv, const ProgramDescription &program);

  /**
   * The same without MPI initialisation, for callers that already hold an
   * MPI_InitFinalize object (the test driver). Returns the exit status and
   * stores the error line (empty on success) in @p error_message.
   */
  int
  run_program_initialized(const std::vector<std::string> &arguments,
                          const ProgramDescription       &program,
                          std::string                    &error_message);
} // namespace meshfrac

#endif
