#include <meshfrac/core/input_error.h>
#include <meshfrac/core/output_directory.h>

#include <fstream>

namespace meshfrac
{
  void
  prepare_output_directory(const std::filesystem::path    &directory,
                           const dealii::ParameterHandler &prm)
  {
    const std::string entry = "Output directory = " + directory.string();
    try
      {
        std::filesystem::create_directories(directory);
      }
    catch (const std::exception &)
      {
        throw InputError(entry + ": cannot create the directory");
      }
    record_parameters(directory, prm);
  }



  void
  record_parameters(const std::filesystem::path    &directory,
                    const dealii::ParameterHandler &prm)
  {
    const std::string entry = "Output directory = " + directory.string();
    std::error_code   error;
    std::filesystem::remove(directory / "summary.json", error);
    std::ofstream out(directory / "parameters.prm");
    prm.print_parameters(out,
                         dealii::ParameterHandler::PRM |
                           dealii::ParameterHandler::KeepDeclarationOrder);
    require_input(!error && static_cast<bool>(out),
                  entry + ": cannot write files there");
  }
} // namespace meshfrac
