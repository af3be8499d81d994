// The static EFG analysis through meshfrac's run path (Solver/Analysis =
// static) on a 10 mm section of the experiment's unnotched tube (OD 41.3 mm,
// wall 0.89 mm, 2 cells through the wall, 1 mm cells) under an internal
// pressure of 1 MPa, open free ends: the true hoop strain of gauges.csv at
// four mid-wall gauges against the Lame solution (doc/verification.md
// section 2.1): eps = ln(1 + u_r(r_m) / r_m), which is ln|F e_theta| of
// the axisymmetric Lame field exactly.
//
// Tolerance 1% (the issue's). Error budget: the faceted circles (chord angle
// 2.9 deg) move the face midpoints inwards by 1 - cos(1.45 deg) = 3e-4 of
// the radius; linear MLS with h = 0.45 .. 1 mm on a field that varies on
// the scale of r ~ 20 mm contributes a few 1e-4; observed: printed (0.1%).
//
// The run is done twice: with the direct solver (the default below EFG/Direct
// solver limit) and with CG + ML (Direct solver limit = 0). The CG solve
// stops at the relative residual 1e-10; the gauge strains of both agree to
// 1e-6 relative (the error of a residual r in the displacement is at most
// cond(K) |r|; the observed difference is ~1e-9, printed as a bound).
// Both runs must report the relative residual within EFG/Solver tolerance,
// all six rigid-body modes free and removed and no unseen particle.

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

namespace
{
  constexpr double p = 1e6, E = 69e9, nu = 0.33;

  /// The static run's input, with EFG/Direct solver limit @p limit.
  std::string
  static_tube_input(const unsigned int limit)
  {
    std::ostringstream input;
    input << "set Output directory = result\n"
          << "subsection Geometry\n  set Tube length = 0.01\n"
          << "  set Notch length = 0\n  set Notch axial position = 0.005\n"
          << "  subsection Mesh\n    set Cell size = 1e-3\n"
          << "    set Far-field cell size = 0\n  end\nend\n"
          << "subsection Solver\n  set Analysis = static\n"
          << "  set End time = 1\nend\n"
          << "subsection Material\n  set Model = elastic\n"
          << "  set Young's modulus = " << E << "\n"
          << "  set Poisson's ratio = " << nu << "\nend\n"
          << "subsection Loading\n  set Model = constant pressure\n"
          << "  set Pressure = " << p << "\nend\n"
          << "subsection Output\n"
          << "  set Gauge points = a:0.005:0, b:0.005:90, c:0.005:180, "
             "d:0.005:270\nend\n"
          << "subsection EFG\n  set Direct solver limit = " << limit
          << "\nend\n";
    return input.str();
  }

  struct Run
  {
    std::vector<double> strains;
    double              iterations;
  };

  Run
  run(meshfrac_test::Log &log, const unsigned int limit)
  {
    meshfrac_test::run_meshfrac(static_tube_input(limit));
    const auto columns = meshfrac_test::read_csv("result/gauges.csv");
    Run        result;
    for (unsigned int k = 1; k < columns.size(); ++k)
      result.strains.push_back(columns[k].back());
    result.iterations = meshfrac_test::summary_entry("solver_iterations");
    log << "gauges.csv rows " << columns[0].size() << ", particles "
        << meshfrac_test::summary_entry("n_particles") << '\n';
    log.check(columns.size() == 5 && columns[0].size() == 1,
              "gauges.csv: time and four gauges, one row");
    log.check(meshfrac_test::summary_entry("relative_residual") <= 1e-10,
              "relative residual within EFG/Solver tolerance");
    log.check(meshfrac_test::summary_entry("n_free_rigid_modes") == 6,
              "all six rigid-body modes free and removed");
    log.check(meshfrac_test::summary_entry("n_unseen_particles") == 0,
              "every particle seen by a quadrature point");
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double a = 0.5 * 0.0413 - 0.00089, b = 0.5 * 0.0413;
  const double r    = 0.5 * (a + b);
  const double A    = p * a * a / (b * b - a * a);
  const double u_r  = ((1 - nu) * A * r + (1 + nu) * A * b * b / r) / E;
  const double lame = std::log(1 + u_r / r);

  const Run direct = run(log, 30000);
  const Run cg     = run(log, 0);
  std::cout << "CG + ML iterations: " << cg.iterations << '\n';

  double error = 0, difference = 0;
  for (unsigned int k = 0; k < direct.strains.size(); ++k)
    {
      error =
        meshfrac_test::nan_max(error, std::abs(direct.strains[k] / lame - 1));
      difference = meshfrac_test::nan_max(
        difference, std::abs(cg.strains[k] - direct.strains[k]) / lame);
    }
  log << "Lame hoop strain at mid-wall [microstrain] " << lame * 1e6
      << std::setprecision(2) << "; largest relative error of the gauges "
      << error << '\n'
      << "direct solver: " << direct.iterations
      << " iteration; CG + ML: fewer than 300 iterations: "
      << (cg.iterations < 300 ? "yes" : "no") << std::setprecision(8) << '\n';
  log.check(error < 0.01, "gauge hoop strains within 1% of Lame");
  log.check(difference < 1e-6, "CG + ML and direct gauges agree to 1e-6");
  log.check(cg.iterations < 300,
            "CG + ML converges in fewer than 300 iterations");
  return log.status();
}
