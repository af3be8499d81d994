// Energy conservation of the explicit Mindlin shell over 10 breathing
// periods (issue 8): the set-up of shell_breathing (unnotched 10 mm tube
// section, elastic, fixed ends, 1 MPa applied suddenly, no damping), run to
// 10 periods T = 23.8 us (about 3,000 steps at dt = 0.5 x the element
// eigenvalue bound 1.74e-7 s).
//
// Checked, from statistics.csv (a row every step): the largest
// |kinetic + internal - external| over the run divided by the peak energy
// (the largest of kinetic energy, |internal energy| and |external work|,
// as the solver's guard defines it) stays below 0.5%: central difference is
// symplectic and the system linear, so the error stays bounded at O(dt^2)
// of the mode's energy; the trapezoidal works of a constant load are exact.
// Also: no drift - the largest error of periods 5-10 is at most 1.5 times
// that of periods 0-5. Printed in percent to 1e-4 %.
//
// The independent energy account (doc/theory.md section 1.6: the elastic
// energy of the points' stresses, not the work of the forces, plus kinetic
// energy against the external work) must close to 0.25% of the peak energy
// at every row: for this elastic run only the scheme's shadow term and the
// hypoelastic update's departure from a potential (relative O(strain),
// 1e-4 here) remain, while a stress update 1% too stiff shows as 1% of the
// stored energy, which reaches the peak energy at each maximum expansion
// (explicit_energy_account shows it fail). Printed in percent to 1e-4 %.
//
// Same output on 1 and 2 ranks.

#include "shell_explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double period = meshfrac_test::axially_fixed_breathing_period();
  const double end    = 10 * period;
  meshfrac_test::run_meshfrac(
    meshfrac_test::shell_tube_section_input(1e6, end));

  // Columns: time, step, dt, kinetic, internal, plastic, external, ...
  const auto  s = meshfrac_test::read_csv("result/statistics.csv");
  const auto &t = s[0], &kinetic = s[3], &internal = s[4], &external = s[6];
  double      peak = 0;
  for (unsigned int i = 0; i < t.size(); ++i)
    peak = std::max(
      {peak, kinetic[i], std::abs(internal[i]), std::abs(external[i])});
  std::array<double, 2> worst = {{0, 0}};
  for (unsigned int i = 0; i < t.size(); ++i)
    {
      double &half = worst[t[i] <= 0.5 * end ? 0 : 1];
      half =
        std::max(half, std::abs(kinetic[i] + internal[i] - external[i]) / peak);
    }
  const double largest = std::max(worst[0], worst[1]);
  const double account = meshfrac_test::largest_account_error(s);

  log << std::fixed << std::setprecision(2)
      << "simulated time / breathing period: " << t.back() / period << '\n'
      << std::setprecision(4)
      << "max |kinetic + internal - external| / peak energy: " << 100 * largest
      << "%\n"
      << "  over periods 0-5: " << 100 * worst[0]
      << "%, over periods 5-10: " << 100 * worst[1] << "%\n"
      << "max independent account error / peak energy: " << 100 * account
      << "%\n";
  std::cout << "energy error " << largest << ", peak energy " << peak << " J, "
            << t.size() << " rows\n";
  log.check(t.back() >= end * (1 - 1e-9), "10 breathing periods simulated");
  log.check(largest < 5e-3,
            "energy conserved to 0.5% of the peak energy over 10 periods");
  log.check(worst[1] <= 1.5 * worst[0],
            "no drift: the error of periods 5-10 at most 1.5 x that of 0-5");
  log.check(account < 2.5e-3,
            "independent energy account to 0.25% of the peak energy");
  return log.status();
}
