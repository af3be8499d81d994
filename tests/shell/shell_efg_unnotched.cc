// EFG against the Mindlin shell on prm/unnotched_elastic.prm (issue 8:
// 40 mm unnotched section, Taylor wave, elastic, fixed ends, gauges at 10,
// 20 and 30 mm), short and at 1 mm cells: the first peak of the hoop strain
// at every gauge (the response to the passing front: the first local
// maximum above half of the largest value, as scripts/compare_runs.py
// defines it) of the two methods agrees within 3% (the target).
// End time 30 us: the last first peak (g30) is at 23 us.
//
// Error budget (doc/shell.md, "EFG against shell", the resolution study
// over 100 us): the first peaks of the EFG at 0.5 mm and the shell at 1 mm
// differ by at most 1.2%; the EFG's first peaks at 1 mm are within 0.5% of
// its 0.5 mm ones, the shell's at 1 mm within 0.1% of its 0.667 mm ones:
// at most 1.8% together, measured -1.4%, -0.3%, -1.5%. At 2 mm the EFG's
// first peak at g30 is 4% off its 0.5 mm value, hence 1 mm. The largest
// peaks and the frequencies need the whole 100 us (several reflections at
// the ends) and the EFG at 0.5 mm: they are measured with the commands of
// doc/shell.md, not here.
//
// Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

namespace
{
  /// The first local maximum of @p signal above half of its largest value.
  double
  first_peak(const std::vector<double> &signal)
  {
    const double largest = *std::max_element(signal.begin(), signal.end());
    unsigned int i       = 0;
    while (signal[i] <= 0.5 * largest)
      ++i;
    while (i + 1 < signal.size() && signal[i + 1] >= signal[i])
      ++i;
    return signal[i];
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  std::ifstream      file(MESHFRAC_SOURCE_DIR "/prm/unnotched_elastic.prm");
  std::ostringstream prm;
  prm << file.rdbuf();

  std::vector<std::vector<std::vector<double>>> gauges;
  for (const std::string method : {"EFG", "Mindlin shell"})
    {
      const std::string directory = method == "EFG" ? "efg" : "shell";
      meshfrac_test::run_meshfrac(
        prm.str() + "set Output directory = " + directory +
        "\nsubsection Geometry\n  subsection Mesh\n    set Cell size = 1e-3\n"
        "  end\nend\nsubsection Solver\n  set Method = " +
        method + "\n  set End time = 3e-5\nend\n");
      gauges.push_back(meshfrac_test::read_csv(directory + "/gauges.csv"));
    }

  log << std::fixed;
  for (unsigned int g = 1; g < gauges[0].size(); ++g)
    {
      const double efg        = first_peak(gauges[0][g]),
                   shell      = first_peak(gauges[1][g]),
                   difference = shell / efg - 1;
      const std::string name  = "g" + std::to_string(10 * g);
      log << name << ": first peak [microstrain] EFG " << std::setprecision(1)
          << 1e6 * efg << ", shell " << 1e6 * shell << ", difference "
          << std::setprecision(2) << 100 * difference << "%\n";
      log.check(std::abs(difference) < 0.03, name + ": first peaks within 3%");
    }
  log.check(gauges[0].size() == 4, "three gauges");
  return log.status();
}
