// Pinched cylinder with rigid end diaphragms (doc/verification.md section
// 5.2): the radial displacement under the unit load against
// 1.8248e-5, on one octant.
//
// Tolerance 2% (the issue's) at 32 x 32: this bending-dominated problem
// with a concentrated load converges slowly from below (measured -7.0% at
// 16 x 16, -1.1% at 32 x 32; doc/shell.md); the 16 x 16 value (bound 15%)
// must lie below the 32 x 32 one.

#include "shell_test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  meshfrac_test::report_obstacle_convergence(
    log,
    "pinched cylinder",
    meshfrac_test::ObstacleCourse::pinched_cylinder,
    16,
    32,
    0.15,
    0.02);
  return log.status();
}
