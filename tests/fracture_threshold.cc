// No breaking below the threshold (issue 7): the unnotched, axially fixed
// 10 mm tube section (explicit_test_tools.h), elastic, internal pressure
// p = 10 MPa ramped over 4 breathing periods (quasi-static: the residual
// oscillation of a ramp of whole periods vanishes) and held for half a
// period. Equilibrium gives the mean hoop stress through the wall exactly,
// sigma_m = p a / h (a the inner radius); the hoop stress is the max
// principal stress (radial ~ -p/2, axial nu (sigma_r + sigma_theta)), and
// the smoothed stress of the criterion is close to the wall mean (the Lame
// gradient across the wall is +-2%, the remaining dynamic overshoot below
// 2%). Checks:
//
// - critical stress sigma_m / 0.9: not a single bond breaks;
// - critical stress sigma_m / 1.1: bonds break (the criterion is live).
//
// The same for the Mindlin shell reference (Solver/Method = Mindlin shell)
// and its element erosion (statistics.csv's broken_bonds column holds the
// eroded elements): its mid-surface carries the pressure's resultant
// p a / R, so its membrane hoop stress is p a / h as well, and the
// criterion is evaluated at every through-thickness point (the bending
// stresses of the axially fixed, radially free section stay below 1%).

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  log << std::fixed << std::setprecision(4);

  const double E = 69e9, rho = 2719, p = 10e6, yield = 275e6;
  const double outer_radius = 0.5 * 0.0413, h = 0.00089;
  const double a       = outer_radius - h;
  const double R       = outer_radius - 0.5 * h;
  const double period  = 2 * M_PI * R / std::sqrt(E / rho);
  const double sigma_m = p * a / h;

  const auto broken_bonds = [&](const double       load_fraction,
                                const std::string &method) {
    std::ostringstream fracture;
    fracture << std::setprecision(17) << "subsection Fracture\n"
             << "  set Critical stress factor = "
             << sigma_m / load_fraction / yield << "\nend\n"
             << "subsection Solver\n  set Method = " << method << "\nend\n";
    meshfrac_test::run_meshfrac(
      meshfrac_test::tube_section_input(
        p, "elastic", 4.5 * period, "fixed ends", 4 * period) +
      fracture.str());
    const auto statistics = meshfrac_test::read_csv("result/statistics.csv");
    return statistics[7].back();
  };

  log << "mean hoop stress p a / h [MPa]: " << sigma_m / 1e6 << '\n';
  for (const std::string method : {"EFG", "Mindlin shell"})
    {
      const std::string what =
        method == "EFG" ? "broken bonds" : "eroded elements";
      const double below = broken_bonds(0.9, method);
      log << method << ": " << what
          << " at 0.9 x the critical stress: " << below << '\n';
      log.check(below == 0, "nothing breaks below the threshold");
      const double above = broken_bonds(1.1, method);
      log.check(above > 0, what + " at 1.1 x the critical stress");
    }
  return log.status();
}
