// Scordelis-Lo roof with the MITC4 shell (doc/verification.md section
// 5.1): the vertical displacement at the middle of the free edge
// against 0.3024, on a quarter of the roof.
//
// Tolerance 2% (the issue's) at 16 x 16: the MITC4 element converges on
// this problem from below (measured -2.6% at 8 x 8, -1.1% at 16 x 16;
// doc/shell.md has the table); the reference is a deep-shell series value
// about 0.6% above the converged solution of degenerated shell elements
// (0.3006), so that -0.6% is the floor of the error. The 8 x 8 value
// (bound 5%) must lie below the 16 x 16 one (monotone convergence).

#include "shell_test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  meshfrac_test::report_obstacle_convergence(
    log,
    "Scordelis-Lo",
    meshfrac_test::ObstacleCourse::scordelis_lo_roof,
    8,
    16,
    0.05,
    0.02);
  return log.status();
}
