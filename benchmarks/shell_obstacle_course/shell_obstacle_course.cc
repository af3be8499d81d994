// Convergence of the MITC4 shell on the obstacle course (doc/verification.md
// section 5): prints the markdown table of doc/shell.md - each problem on n x n
// meshes of its symmetric part, the value, the reference and the relative
// error. Runs on any number of MPI ranks (the same numbers).
//
//   cmake -S . -B build -DMESHFRAC_BENCHMARKS=ON
//   cmake --build build --target meshfrac-benchmark-shell-obstacle-course
//   build/meshfrac-benchmark-shell-obstacle-course

#include "shell_obstacle_course.h"

#include <deal.II/base/mpi.h>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  using Problem =
    std::function<meshfrac_test::ObstacleCourse::ObstacleResult(unsigned int,
                                                                MPI_Comm)>;

  void
  row(const std::string &name, const unsigned int n, const Problem &problem)
  {
    const auto result = problem(n, MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "| " << name << " | " << n << " x " << n << " | "
                << result.n_dofs << " | " << std::setprecision(5)
                << std::scientific << result.value << " | " << result.reference
                << " | " << std::fixed << std::setprecision(4)
                << result.relative_error() << " |\n"
                << std::defaultfloat;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using namespace meshfrac_test::ObstacleCourse;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "| problem | mesh | unknowns | value | reference | "
                 "relative error |\n"
              << "|---|---|---|---|---|---|\n";
  for (const unsigned int n : {4, 8, 16, 32})
    row("Scordelis-Lo roof (quarter)", n, scordelis_lo_roof);
  for (const unsigned int n : {8, 16, 32, 64})
    row("pinched cylinder (octant)", n, pinched_cylinder);
  for (const unsigned int n : {4, 8, 16, 32})
    row("pinched hemisphere (quarter)", n, pinched_hemisphere);
  for (const auto &entry : plate_supports)
    for (const double slenderness : {10., 100., 1000.})
      for (const unsigned int n : {8, 16})
        row("plate, " + entry.first +
              ", a/t = " + std::to_string(static_cast<int>(slenderness)),
            n,
            [&](const unsigned int m, const MPI_Comm comm) {
              return square_plate(m, slenderness, entry.second, comm);
            });
}
