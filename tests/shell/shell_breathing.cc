// Breathing (n = 0) mode of the explicit Mindlin shell (Solver/Method =
// Mindlin shell, Analysis = explicit dynamics, run through Simulation like
// the executable): the unnotched 10 mm section of the experiment's tube (OD
// 41.3 mm, wall 0.89 mm; mid-surface mesh of 2 mm cells, 65 x 6 vertices),
// elastic, axially fixed ends, 1 MPa applied suddenly, 3.3 periods. Read
// back from gauges.csv (hoop strain ln|F e_theta| on the mid-surface at the
// gauge "mid"):
//
// - frequency within 2% of f = (1 / 2 pi R) sqrt(E / (rho (1 - nu^2)))
//   (doc/verification.md section 3.1; fixed ends: plane strain along the
//   axis), from the upward crossings of the mean hoop strain over 3
//   periods. The rotary inertia is not scaled, and a uniform breathing
//   state has no rotation, so only the translational mass enters;
// - peak hoop strain within 5% of 2 (1 - nu^2) p R / (E h) (twice the
//   static hoop strain of the axially fixed thin tube), and within 1% of
//   2 (1 - nu^2) p r_i / (E h): the shell carries the pressure's resultant
//   p r_i / r_m on the mid-surface, 2.2% less than p. 1%: the polygonal
//   mid-surface (the static shell_tube_pressure is 0.2% low) and the
//   sampling of the peak at the time step (~1/300 of a period, 5e-5).
//
// Same output on 1 and 2 ranks.

#include "shell_explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, nu = 0.33, p = 1e6, h = 0.00089;
  const double R      = 0.5 * 0.0413 - 0.5 * h;
  const double period = meshfrac_test::axially_fixed_breathing_period();

  meshfrac_test::run_meshfrac(
    meshfrac_test::shell_tube_section_input(p, 3.3 * period));

  const auto   gauges = meshfrac_test::read_csv("result/gauges.csv");
  const auto  &t = gauges[0], &strain = gauges[1];
  double       sum = 0;
  unsigned int n   = 0;
  for (unsigned int i = 0; i < t.size(); ++i)
    if (t[i] <= 3 * period)
      {
        sum += strain[i];
        ++n;
      }
  const auto   crossings = meshfrac_test::upward_crossings(t, strain, sum / n);
  const double measured_period =
    crossings.size() > 1 ?
      (crossings.back() - crossings.front()) / (crossings.size() - 1) :
      0;
  const double frequency_error = period / measured_period - 1;
  const double peak           = *std::max_element(strain.begin(), strain.end());
  const double thin_tube      = 2 * (1 - nu * nu) * p * R / (E * h);
  const double with_resultant = thin_tube * (R - 0.5 * h) / R;

  log << std::fixed << std::setprecision(3) << "closed-form frequency "
      << 1e-3 / period << " kHz, measured " << 1e-3 / measured_period
      << " kHz over " << crossings.size() - 1 << " periods: relative error "
      << std::setprecision(2) << 100 * frequency_error << "%\n"
      << std::setprecision(4)
      << "peak hoop strain / 2 (1 - nu^2) p R / (E h): " << peak / thin_tube
      << '\n'
      << "peak hoop strain / 2 (1 - nu^2) p r_i / (E h): "
      << peak / with_resultant << '\n';
  std::cout << "frequency error " << frequency_error << ", peak " << peak
            << ", thin tube " << thin_tube << '\n';
  log.check(crossings.size() >= 3, "at least 2 periods measured");
  log.check(std::abs(frequency_error) < 0.02, "frequency within 2%");
  log.check(std::abs(peak / thin_tube - 1) < 0.05,
            "peak within 5% of 2 (1 - nu^2) p R / (E h)");
  log.check(std::abs(peak / with_resultant - 1) < 0.01,
            "peak within 1% of 2 (1 - nu^2) p r_i / (E h)");
  return log.status();
}
