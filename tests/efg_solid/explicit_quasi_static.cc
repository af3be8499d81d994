// Quasi-static ramp of the internal pressure (issue 4): the 10 mm tube
// section with free ends (open ends, sigma_z = 0), elastic, p = 1 MPa
// reached linearly over a ramp of 4 breathing periods T = 2 pi R /
// sqrt(E / rho) (free axial strain), then held for one more period. The
// response to a linear ramp of duration T_r leaves a free oscillation of
// relative amplitude |sin(omega T_r / 2)| / (omega T_r / 2), which vanishes
// for T_r = 4 T; the mean of the hoop strain over the last period must be
// within 2% of the Lame value at the mid-wall radius (doc/verification.md
// section 2.1): eps_theta(r) = ((1 - nu) A + (1 + nu) A b^2 / r^2) / E,
// A = p a^2 / (b^2 - a^2). 2%: the discretisation error of the radial
// displacement with 2 cells (3 particle layers) through the wall and the
// 64-sided polygon, observed below 1%. Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, rho = 2719, nu = 0.33, p = 1e6;
  const double b = 0.5 * 0.0413, a = b - 0.00089, r = 0.5 * (a + b);
  const double period = 2 * M_PI * r / std::sqrt(E / rho);
  meshfrac_test::run_meshfrac(meshfrac_test::tube_section_input(
    p, "elastic", 5 * period, "free", 4 * period));

  const auto gauges = meshfrac_test::read_csv("result/gauges.csv");
  double     sum = 0, weight = 0;
  for (unsigned int i = 1; i < gauges[0].size(); ++i)
    if (gauges[0][i] > 4 * period)
      {
        const double dt = gauges[0][i] - gauges[0][i - 1];
        sum += 0.5 * (gauges[1][i] + gauges[1][i - 1]) * dt;
        weight += dt;
      }
  const double mean  = sum / weight;
  const double A     = p * a * a / (b * b - a * a);
  const double lame  = ((1 - nu) * A + (1 + nu) * A * b * b / (r * r)) / E;
  const double error = mean / lame - 1;
  std::cout << "mean hoop strain " << mean << ", Lame " << lame
            << ", relative error " << error << '\n';
  log << "hoop strain after the ramp within 2% of the Lame value: "
      << (std::abs(error) < 0.02 ? "yes" : "no") << '\n';
  log.check(std::abs(error) < 0.02, "quasi-static hoop strain (Lame)");
  return log.status();
}
