// The TEST_TARGET of the .prm tests: runs meshfrac on the parameter file
// in-process (so that it works under mpirun) and writes to "output" what a
// test compares: the exit status, the error line (with the directory of the
// parameter file removed) and the entries of summary.json that do not depend
// on the machine (no timings, no rank count), numbers with 8 significant
// digits so that numdiff compares them with its tolerances.

#include <cstdio>
#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <meshfrac/application/program.h>
#include <meshfrac/application/simulation.h>
#include <regex>
#include <sstream>

namespace
{
  std::string
  replace_all(std::string text, const std::string &from, const std::string &to)
  {
    for (std::size_t at = text.find(from);
         !from.empty() && at != std::string::npos;
         at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }

  /// Rewrite every number in @p text with 8 significant digits.
  std::string
  normalise_numbers(const std::string &text)
  {
    static const std::regex number(R"([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
    std::string             result;
    std::size_t             last = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
         it != std::sregex_iterator();
         ++it)
      {
        result += text.substr(last, it->position() - last);
        char buffer[64];
        std::snprintf(buffer, sizeof(buffer), "%.8g", std::stod(it->str()));
        result += buffer;
        last = it->position() + it->length();
      }
    return result + text.substr(last);
  }

  /**
   * Whether the parameter file asks, by the comment line
   * "# compare: error line without decimal numbers", that the decimal
   * numbers of its error line are not compared (the energies of a diverging
   * run amplify round-off); integers such as the step stay.
   */
  bool
  error_numbers_masked(const std::string &prm_file)
  {
    std::ifstream in(prm_file);
    for (std::string line; std::getline(in, line);)
      if (line == "# compare: error line without decimal numbers")
        return true;
    return false;
  }

  std::string
  output_directory_of(const std::string &prm_file)
  {
    dealii::ParameterHandler prm;
    meshfrac::Simulation::declare_parameters(prm);
    prm.parse_input(prm_file, "", true);
    return prm.get("Output directory");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 2)
    {
      std::cerr << "usage: meshfrac-test-driver FILE.prm\n";
      return 1;
    }
  const std::string prm_file = argv[1];
  std::string       error;
  const int         status = meshfrac::run_program_initialized(
    {prm_file},
    {"meshfrac",
             "",
             &meshfrac::Simulation::declare_parameters,
             &meshfrac::Simulation::run_from_parameters},
    error);

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  std::ofstream out("output");
  out << "exit status: " << status << '\n';
  if (!error.empty())
    {
      error =
        replace_all(error,
                    std::filesystem::path(prm_file).parent_path().string() +
                      "/",
                    "");
      if (error_numbers_masked(prm_file))
        error = std::regex_replace(
          error,
          std::regex(
            R"([-+]?[0-9]*\.[0-9]+([eE][-+]?[0-9]+)?|[-+]?[0-9]+[eE][-+]?[0-9]+)"),
          "x");
      out << error << '\n';
    }
  if (status != 0)
    return 0;

  std::ifstream summary(std::filesystem::path(output_directory_of(prm_file)) /
                        "summary.json");
  out << "summary.json:\n";
  static const std::regex skipped(
    "wall_time|per_second|time_.*_s\"|n_mpi_ranks|memory|bytes_per");
  for (std::string line; std::getline(summary, line);)
    if (!std::regex_search(line, skipped))
      out << normalise_numbers(line) << '\n';
  return 0;
}
