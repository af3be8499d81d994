// meshfrac-material as users run it (run_program_initialized with the
// program's own ProgramDescription): a good run writes the CSV with the
// header of architecture.md, one row per step and no temporary file left;
// bad input ends with exit status 1 and one line that names the entry at
// fault, and leaves no CSV behind (the output is written to a temporary file
// and renamed only when complete).

#include "tests.h"

#include <filesystem>
#include <fstream>
#include <meshfrac/application/program.h>
#include <meshfrac/material/material_point_program.h>

namespace
{
  int
  run(const std::string &name, const std::string &text, std::string &error)
  {
    {
      std::ofstream prm(name);
      prm << text;
    }
    return meshfrac::run_program_initialized(
      {name},
      {"meshfrac-material",
       "",
       &meshfrac::Material::MaterialPointProgram::declare_parameters,
       &meshfrac::Material::MaterialPointProgram::run,
       {}},
      error);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  std::string                              error;

  const int     status = run("good.prm",
                         "set Output file = good.csv\n"
                             "subsection Loading path\n"
                             "  set Strain rate = 1e3\n"
                             "  set Adiabatic = true\n"
                             "  set Number of steps = 50\n"
                             "end\n",
                         error);
  std::ifstream csv("good.csv");
  std::string   header, line;
  std::getline(csv, header);
  unsigned int rows = 0;
  while (std::getline(csv, line))
    ++rows;
  log << "good run: exit status " << status << ", header " << header << ", "
      << rows << " rows\n";
  log.check(status == 0 && rows == 51 &&
              header ==
                "time,strain,stress,equivalent_plastic_strain,temperature" &&
              !std::filesystem::exists("good.csv.tmp"),
            "good run writes the CSV");

  const std::pair<std::string, std::string> bad[] = {
    {"negative_rate.prm",
     "set Output file = bad.csv\n"
     "subsection Loading path\n  set Strain rate = -1\nend\n"},
    {"missing_directory.prm", "set Output file = no/such/dir/bad.csv\n"},
    {"bad_exponent.prm",
     "set Output file = bad.csv\n"
     "subsection Material\n  set Rate sensitivity exponent = 0.5\nend\n"},
    {"bad_model.prm",
     "set Output file = bad.csv\n"
     "subsection Material\n  set Model = plastic\nend\n"},
    {"unknown_entry.prm",
     "set Output file = bad.csv\n"
     "subsection Loading path\n  set Strain rates = 1\nend\n"}};
  for (const auto &[name, text] : bad)
    {
      const int bad_status = run(name, text, error);
      log << name << ": exit status " << bad_status << '\n' << error << '\n';
      log.check(bad_status == 1 && error.find('\n') == std::string::npos &&
                  !std::filesystem::exists("bad.csv") &&
                  !std::filesystem::exists("bad.csv.tmp"),
                "one-line error, no CSV");
    }
  return log.status();
}
