#include <deal.II/base/mpi.h>
#include <iostream>
#include <meshfrac/application/program.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <sstream>

namespace meshfrac
{
  namespace
  {
    std::string
    usage(const ProgramDescription &program)
    {
      return "usage: " + program.name + " FILE.prm | " +
             (program.resume ? "--resume OUTPUT_DIR [--end-time T] | " : "") +
             "--print-parameters | --help";
    }

    /// @p text with its control characters (a binary file given as the
    /// parameter file) shown as '?', so that the error stays one line.
    std::string
    printable(std::string text)
    {
      for (char &c : text)
        if ((c >= 0 && c < ' ') || c == 127)
          c = '?';
      return text;
    }
  } // namespace



  int
  run_program_initialized(const std::vector<std::string> &arguments,
                          const ProgramDescription       &program,
                          std::string                    &error_message)
  {
    error_message.clear();
    const bool is_root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    try
      {
        dealii::ParameterHandler prm;
        program.declare_parameters(prm);

        if (program.resume && !arguments.empty() && arguments[0] == "--resume")
          {
            require_input((arguments.size() == 2 ||
                           (arguments.size() == 4 &&
                            arguments[2] == "--end-time")),
                          "--resume takes an output directory and optionally "
                          "--end-time T; " +
                            usage(program));
            const ResumeRequest request{arguments[1],
                                        arguments.size() == 4 ? arguments[3] :
                                                                ""};
            parse_parameter_file(prm, request.directory + "/parameters.prm");
            program.resume(prm, request);
            return 0;
          }
        if (arguments.size() != 1)
          throw InputError("expected exactly one argument; " + usage(program));

        const std::string &argument = arguments[0];
        if (argument == "--print-parameters")
          {
            if (is_root)
              prm.print_parameters(
                std::cout,
                dealii::ParameterHandler::PRM |
                  dealii::ParameterHandler::KeepDeclarationOrder);
            return 0;
          }
        if (argument == "--help" || argument == "-h")
          {
            if (is_root)
              std::cout << program.name << ": " << program.purpose << '\n'
                        << usage(program) << '\n';
            return 0;
          }
        if (!argument.empty() && argument[0] == '-')
          throw InputError("unknown option '" + argument + "'; " +
                           usage(program));

        parse_parameter_file(prm, argument);
        program.run(prm, argument);
        return 0;
      }
    catch (const InputError &e)
      {
        error_message = program.name + ": error: " + e.what();
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info(info);
        error_message =
          program.name + ": error: " + collapse_whitespace(info.str());
      }
    catch (const std::exception &e)
      {
        error_message =
          program.name + ": error: " + collapse_whitespace(e.what());
      }
    error_message = printable(error_message);
    if (is_root)
      std::cerr << error_message << std::endl;
    return 1;
  }



  int
  run_program(int argc, char **argv, const ProgramDescription &program)
  {
    try
      {
        dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
        std::string                              error_message;
        return run_program_initialized(std::vector<std::string>(argv + 1,
                                                                argv + argc),
                                       program,
                                       error_message);
      }
    catch (const std::exception &e)
      {
        std::cerr << program.name << ": error: " << e.what() << std::endl;
        return 1;
      }
  }
} // namespace meshfrac
