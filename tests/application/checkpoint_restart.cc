// Checkpoint and restart (doc/verification.md section 14): a notched tube
// whose ligament fails and whose crack runs (Zhou material, fracture on) is
// run uninterrupted to 8 us with a checkpoint every 3 us; a copy of its
// output directory without summary.json stands for a run that was stopped
// after its checkpoint at 6 us (after the first crack facets, at 5 us) -
// its files run on past the checkpoint, as an interrupted run's do. `meshfrac
// --resume` of that copy must give the same statistics.csv, gauges.csv,
// crack_tips.csv, crack.pvd, solution.pvd, last crack output and summary.json
// (timings and memory aside) as the uninterrupted run, line for line in their
// printed digits: the checkpoint holds the whole state, so the resumed run
// takes the same floating-point operations. Both fracture models: cohesive
// bonds (their opening history) and the crack-tip model (its tips and
// segments); and the cohesive one with nodal integration (EFG/Integration =
// particles: the stabilisation is rebuilt for the restored cuts and failed
// points). Also: a checkpoint of another parameters.prm and one of another
// number of ranks are refused with one line.

#include "checkpoint_test_tools.h"

#include <tuple>

namespace
{
  namespace fs = std::filesystem;

  using meshfrac_test::root;

  /// The checkpoint directories of @p directory, oldest first.
  std::vector<fs::path>
  checkpoints_in(const std::string &directory)
  {
    std::vector<fs::path> found;
    for (const auto &entry : fs::directory_iterator(directory))
      if (entry.path().filename().string().rfind("checkpoint-", 0) == 0)
        found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    return found;
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  const double                             end_time = 8e-6, interval = 3e-6;

  for (const auto &[tag, propagation, integration] :
       {std::make_tuple("cohesive", "stress", "cell Gauss"),
        std::make_tuple("tips", "crack tip opening angle", "cell Gauss"),
        std::make_tuple("nodal", "stress", "particles")})
    {
      const std::string full    = std::string("full_") + tag,
                        resumed = std::string("resumed_") + tag;
      log << "# " << tag << '\n';
      if (root())
        {
          fs::remove_all(full);
          fs::remove_all(resumed);
          std::ofstream(full + ".prm")
            << meshfrac_test::cracking_tube_prm(full,
                                                propagation,
                                                end_time,
                                                interval)
            << "subsection EFG\n  set Integration = " << integration
            << "\nend\n"
            // The particles at the notch root peak lower than the Gauss
            // points next to it (measured: a factor 2 starts the crack at
            // 8 us): 1.5 starts it before the checkpoint at 6 us.
            << (std::string(integration) == "particles" ?
                  "subsection Fracture\n  set Critical stress factor = "
                  "1.5\nend\n" :
                  "");
        }
      MPI_Barrier(MPI_COMM_WORLD);
      std::string error;
      log.check(meshfrac::run_program_initialized(
                  {full + ".prm"}, meshfrac_test::meshfrac_program(), error) ==
                  0,
                "the uninterrupted run ends normally" +
                  (error.empty() ? "" : ": " + error));
      if (root())
        {
          fs::copy(full, resumed, fs::copy_options::recursive);
          fs::remove(resumed + "/summary.json");
        }
      MPI_Barrier(MPI_COMM_WORLD);
      log.check(checkpoints_in(resumed).size() == 2,
                "the last two checkpoints are kept");
      const double facets =
        meshfrac_test::statistics_at(resumed, 13, 2 * interval);
      log.check(facets > 0,
                "the run resumes after its first crack facets (" +
                  std::string(facets > 0 ? "some" : "none") + " at 6 us)");
      log.check(
        meshfrac::run_program_initialized({"--resume", resumed},
                                          meshfrac_test::meshfrac_program(),
                                          error) == 0,
        "the resumed run ends normally" + (error.empty() ? "" : ": " + error));
      meshfrac_test::same_results(log, full, resumed);
    }

  // A checkpoint is refused, with one line, after its parameters.prm was
  // changed, and when it was written by another number of ranks.
  if (root())
    {
      std::ofstream("resumed_tips/parameters.prm", std::ios::app) << "\n";
      const fs::path header =
        checkpoints_in("resumed_cohesive").back() / "header";
      std::vector<std::string> lines = meshfrac_test::file_lines(header);
      std::ofstream            out(header);
      for (const std::string &line : lines)
        out << (line.rfind("ranks ", 0) == 0 ? "ranks 7" : line) << '\n';
    }
  MPI_Barrier(MPI_COMM_WORLD);
  for (const auto &[directory, expected] :
       {std::make_pair("resumed_tips", "another parameters.prm"),
        std::make_pair("resumed_cohesive", "written by 7 MPI ranks")})
    {
      std::string error;
      const int   status =
        meshfrac::run_program_initialized({"--resume", directory},
                                          meshfrac_test::meshfrac_program(),
                                          error);
      log.check(status != 0 && error.find(expected) != std::string::npos &&
                  error.find('\n') == std::string::npos,
                std::string("a checkpoint ") + expected + " is refused");
    }
  return log.status();
}
