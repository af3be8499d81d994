// meshfrac-detonation as a program (run in-process, serial and under mpirun):
// bad parameter files end with one line "meshfrac-detonation: error: ..."
// that names the entry and a non-zero status, before any output is written;
// a gas state that loses positivity stops with a diagnostic naming the cell,
// position, stage and step; a short valid run writes summary.json,
// pressure_history.txt and front.csv (rank 0 computes, every rank returns the
// same status) with the CJ state of the default gas.

#include "tests.h"

#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <meshfrac/application/program.h>
#include <meshfrac/loading/detonation_run.h>
#include <meshfrac/loading/pressure_table.h>

namespace
{
  const meshfrac::ProgramDescription program{
    "meshfrac-detonation",
    "test",
    &meshfrac::Loading::declare_detonation_parameters,
    &meshfrac::Loading::run_detonation,
    {}};

  /// Run the program on a parameter file with @p text; log status and error.
  int
  run(meshfrac_test::Log &log, const std::string &name, const std::string &text)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream(name) << text;
    MPI_Barrier(MPI_COMM_WORLD);
    std::string error;
    const int   status =
      meshfrac::run_program_initialized({name}, program, error);
    log << name << ": status " << status << (error.empty() ? "" : ": " + error)
        << '\n';
    return status;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  using namespace meshfrac::Loading;

  const std::string short_run =
    "set Output directory = out_short\n"
    "subsection Tube\n  set Length = 0.1\nend\n"
    "subsection Numerics\n  set Number of cells = 200\n"
    "  set End time = 3e-5\nend\n"
    "subsection Output\n  set Plot = false\n"
    "  set Plot stations = 0.05\n"
    "  set Progress interval = 0\nend\n";
  bool all_failed = true;
  for (
    const auto &[name, text] : std::vector<std::pair<std::string, std::string>>{
      {"unknown_entry.prm", "subsection Tube\n  set Lenght = 1\nend\n"},
      {"zero_length.prm", "subsection Tube\n  set Length = 0\nend\n"},
      {"gamma_one.prm", "subsection Gas\n  set Product gamma = 1\nend\n"},
      {"bad_limiter.prm",
       "subsection Numerics\n  set Limiter = superbee\nend\n"},
      {"interval.prm", "subsection Output\n  set Output interval = 1\nend\n"},
      {"station.prm", "subsection Output\n  set Plot stations = 0.1, 2\nend\n"},
      {"ignition.prm",
       "subsection Reaction\n  set Model = Arrhenius\n  set Ignition length = 0\nend\n"}})
    all_failed = run(log, name, text) != 0 && all_failed;
  log.check(all_failed, "every bad parameter file fails");
  log.check(!std::filesystem::exists("output/detonation"),
            "no output directory for bad parameter files");

  // A state without positivity: the diagnostic names the cell.
  try
    {
      GasParameters       gas;
      EulerSettings       settings;
      ReactiveEulerSolver solver(TwoGammaGas(gas), settings);
      solver.set_initial_state([](const double x) {
        return GasState{1, 0, x > 0.5 && x < 0.501 ? -1. : 1e5, 1};
      });
      log << "no error\n";
    }
  catch (const std::runtime_error &e)
    {
      log << e.what() << '\n';
    }

  const int status = run(log, "short.prm", short_run);
  log.check(status == 0, "short run succeeds");
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ifstream summary("out_short/summary.json");
      std::string   line;
      while (std::getline(summary, line))
        if (line.find("cj_") != std::string::npos ||
            line.find("n_stations") != std::string::npos ||
            line.find("n_times") != std::string::npos)
          log << line << '\n';
      const PressureTable table =
        PressureTable::read("out_short/pressure_history.txt");
      log << "table: " << table.stations.size()
          << " stations to x = " << table.stations.back() << ", "
          << table.times.size() << " times to t = " << table.times.back()
          << '\n';
      log.check(std::filesystem::exists("out_short/front.csv") &&
                  !std::filesystem::exists("out_short/summary.json.tmp"),
                "front.csv written, no temporary files left");
    }
  return log.status();
}
