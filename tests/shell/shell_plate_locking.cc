// Shear locking of the MITC4 shell: a square plate (side a, uniform load q,
// 16 x 16 mesh, E = 1e6, nu = 0.3), simply supported (hard: w = 0 and the
// twist rotation fixed) and clamped, at a/t = 10, 100, 1000: the centre
// deflection in units of q a^4 / D against Kirchhoff's 0.00406 and 0.00126
// (doc/verification.md section 5.4).
//
// Tolerance 1% at a/t = 1000 (the issue's): a locking-free element keeps
// the thin-plate limit on this mesh; a locking one (pure displacement
// interpolation of the shear) drops by orders of magnitude at a/t = 1000.
// At a/t = 10 the shear deformation of the thick plate adds to the
// deflection (Mindlin plate theory: about +6% simply supported, +20%
// clamped): the ratio to Kirchhoff is printed and must exceed 1; a/t = 100
// lies between (printed). The reference values are rounded to three digits
// (0.004062 and 0.001265), which is part of the error budget.

#include "shell_test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  for (const auto &[support, kind] :
       meshfrac_test::ObstacleCourse::plate_supports)
    {
      for (const double slenderness : {10., 100.})
        {
          const auto result = meshfrac_test::ObstacleCourse::square_plate(
            16, slenderness, kind, MPI_COMM_WORLD);
          log << support << ", a/t = " << slenderness << ": w D / (q a^4) = "
              << meshfrac_test::pinned_scientific(result.value, 5)
              << ", ratio to Kirchhoff " << std::fixed << std::setprecision(4)
              << result.value / result.reference << std::defaultfloat
              << std::setprecision(8) << '\n';
          if (slenderness == 10)
            log.check(result.value > result.reference,
                      support + " thick plate deflects more than Kirchhoff");
        }
      meshfrac_test::report_obstacle(
        log,
        support + ", a/t = 1000",
        meshfrac_test::ObstacleCourse::square_plate(
          16, 1000, kind, MPI_COMM_WORLD),
        0.01);
    }
  return log.status();
}
