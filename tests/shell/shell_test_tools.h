#ifndef meshfrac_tests_shell_test_tools_h
#define meshfrac_tests_shell_test_tools_h

// Helpers shared by the shell tests: print an obstacle-course result with
// its reference and relative error, and check the error against a bound.

#include "shell_obstacle_course.h"
#include "tests.h"

#include <cmath>
#include <string>

namespace meshfrac_test
{
  /**
   * Write "NAME: value V (reference R, relative error E, N unknowns)" and
   * check |E| <= @p tolerance. Returns the relative error. V and R are
   * written by pinned_scientific() with 5 decimals (compared to their 6
   * digits however small), E with 4 decimals.
   */
  inline double
  report_obstacle(Log                                                 &log,
                  const std::string                                   &name,
                  const meshfrac_test::ObstacleCourse::ObstacleResult &result,
                  const double tolerance)
  {
    const double error = result.relative_error();
    log << name << ": value " << pinned_scientific(result.value, 5)
        << " (reference " << pinned_scientific(result.reference, 5)
        << ", relative error " << std::fixed << std::setprecision(4) << error
        << ", " << result.n_dofs << " unknowns)\n"
        << std::defaultfloat << std::setprecision(8);
    log.check(std::abs(error) <= tolerance,
              name + " within " + std::to_string(tolerance) +
                " of the reference");
    return error;
  }
  /**
   * Run the obstacle-course @p problem (one of meshfrac::Solvers'
   * obstacle functions of (n, comm)) on n x n meshes @p coarse and
   * @p fine, report both with the bounds @p coarse_tolerance and
   * @p fine_tolerance and check that the value grows with the mesh
   * (convergence from below, the stiff side).
   */
  template <typename Problem>
  inline void
  report_obstacle_convergence(Log               &log,
                              const std::string &name,
                              const Problem     &problem,
                              const unsigned int coarse,
                              const unsigned int fine,
                              const double       coarse_tolerance,
                              const double       fine_tolerance)
  {
    const auto coarse_result = problem(coarse, MPI_COMM_WORLD);
    const auto fine_result   = problem(fine, MPI_COMM_WORLD);
    const auto mesh          = [](const unsigned int n) {
      return std::to_string(n) + "x" + std::to_string(n);
    };
    report_obstacle(log,
                    name + " " + mesh(coarse),
                    coarse_result,
                    coarse_tolerance);
    report_obstacle(log, name + " " + mesh(fine), fine_result, fine_tolerance);
    log.check(coarse_result.value < fine_result.value,
              mesh(coarse) + " below " + mesh(fine) + " (from below)");
  }
} // namespace meshfrac_test

#endif
