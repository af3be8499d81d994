// Pinched hemisphere with an 18 degree hole (doc/verification.md section
// 5.3): the displacement under an outward load along it
// against 0.094, on one quarter.
//
// Tolerance 2% (the issue's) at 16 x 16 (measured -1.5% at 8 x 8, -1.0% at
// 16 x 16, doc/shell.md; the reference is given to two digits only, so
// that +-0.5% of the error is the reference's own). The 8 x 8 value (bound
// 5%) must lie below the 16 x 16 one.

#include "shell_test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  meshfrac_test::report_obstacle_convergence(
    log,
    "pinched hemisphere",
    meshfrac_test::ObstacleCourse::pinched_hemisphere,
    8,
    16,
    0.05,
    0.02);
  return log.status();
}
