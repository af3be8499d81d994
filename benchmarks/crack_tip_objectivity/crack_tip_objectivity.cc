// Mesh objectivity of the crack-tip model (issue 17; doc/fracture.md, "Crack
// tips"): the onset and kink runs of tests/fracture/fracture_tip_onset and
// fracture_tip_kink on the plate of spacing h = 0.5 mm and on finer ones
// (h / r for each refinement r given on the command line; default 1 2; a
// fraction is a coarser plate: 0.5 is the 1 mm plate of the tests).
// Prints, per refinement, the onset traction of the centre crack for
// a = 4 and 6 mm against K = K_c, their ratio against the closed form, and
// the first kink of each tip of the inclined crack against the maximum
// tangential stress angle; then the change from the first refinement to each
// other (the bounds: onset within 10%, kink within 5 degrees).
// Run: bash benchmarks/crack_tip_objectivity/run.sh (mpirun -np 2
// ./build/meshfrac-benchmark-crack-tip-objectivity 1 2).

#include "fracture_test_tools.h"

#include <cstdlib>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::vector<double> refinements;
  for (int i = 1; i < argc; ++i)
    refinements.push_back(std::atof(argv[i]));
  if (refinements.empty())
    refinements = {1, 2};

  const double degree = M_PI / 180;
  struct Row
  {
    double       r;
    double       onset_4, onset_6, expected_4, expected_6;
    std::vector<double> kinks;
  };
  std::vector<Row> rows;
  for (const double r : refinements)
    {
      Row row{r, 0, 0, 0, 0, {}};
      const auto small = meshfrac_test::crack_tip_onset(0.004, r);
      const auto large = meshfrac_test::crack_tip_onset(0.006, r);
      row.onset_4      = small.onset;
      row.expected_4   = small.expected;
      row.onset_6      = large.onset;
      row.expected_6   = large.expected;
      for (const auto &tip : meshfrac_test::crack_tip_kink(r))
        row.kinks.push_back(tip.segments >= 2 ? tip.kink / degree : NAN);
      rows.push_back(row);
      if (root)
        {
          std::cout << std::fixed << std::setprecision(2) << "h = "
                    << 0.5 / r << " mm: onset a = 4 mm " << row.onset_4 / 1e6
                    << " MPa (" << 100 * (row.onset_4 / row.expected_4 - 1)
                    << "% from K = K_c), a = 6 mm " << row.onset_6 / 1e6
                    << " MPa (" << 100 * (row.onset_6 / row.expected_6 - 1)
                    << "%), ratio " << std::setprecision(3)
                    << row.onset_4 / row.onset_6 << " (closed form "
                    << row.expected_4 / row.expected_6 << "); kinks"
                    << std::setprecision(2);
          for (const double k : row.kinks)
            std::cout << ' ' << k;
          std::cout << " deg (maximum tangential stress "
                    << meshfrac_test::crack_tip_kink_expected() / degree
                    << ")" << std::endl;
        }
    }
  if (root)
    for (unsigned int i = 1; i < rows.size(); ++i)
      {
        std::cout << std::fixed << std::setprecision(2) << "h = 0.5 mm -> "
                  << 0.5 / rows[i].r << " mm: onset change a = 4 mm "
                  << 100 * (rows[i].onset_4 / rows[0].onset_4 - 1)
                  << "%, a = 6 mm "
                  << 100 * (rows[i].onset_6 / rows[0].onset_6 - 1)
                  << "%; kink change";
        for (unsigned int t = 0;
             t < std::min(rows[i].kinks.size(), rows[0].kinks.size());
             ++t)
          std::cout << ' ' << rows[i].kinks[t] - rows[0].kinks[t];
        std::cout << " deg" << std::endl;
      }
  return 0;
}
