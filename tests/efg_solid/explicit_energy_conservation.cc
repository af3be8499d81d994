// Energy conservation of the explicit EFG solver over a long elastic run
// (issue 4: "elastic run with no damping conserves total energy (kinetic +
// internal - external work) to 0.5% of the peak energy over 10 periods").
//
// Set-up as in explicit_breathing: the unnotched 10 mm section of the
// experiment's tube (OD 41.3 mm, wall 0.89 mm, 2 mm cells, 2 through the
// wall, 1365 particles on the mesh vertices), elastic, axially fixed ends, an
// internal pressure of 1 MPa applied suddenly (Ramp time = 0), no damping.
// The run lasts 10 breathing periods, T = 2 pi R / sqrt(E / (rho (1 -
// nu^2))) = 23.8 us (doc/verification.md section 3.1), about 6,600 steps.
//
// Checked, from statistics.csv (a row every step): the largest
// |kinetic + internal - external| over all rows, divided by the peak energy
// (the largest of kinetic energy, |internal energy| and |external work| over
// the run, as the solver's energy guard defines it), must stay below 0.5%.
// Why this holds: central difference is symplectic, so with no damping its
// energy error stays bounded (it does not grow with the number of periods)
// and is O(dt^2) relative to the energy of the mode; the works are
// accumulated with the trapezoidal rule, whose start-up error at the sudden
// load is one step's work out of the ~600 steps of a period. Also checked:
// the error does not grow - the largest error over the last 5 periods is at
// most 1.5 times the one over the first 5 (a drifting scheme would roughly
// double it). The measured values are printed in percent to 1e-4 % (1e-6
// of the peak energy); measured: 0.0014 % on 1 and 2 ranks, far inside the
// 0.5 %.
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

#include "explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double       period = meshfrac_test::axially_fixed_breathing_period();
  const unsigned int n_periods = 10;
  const double       pressure  = 1e6;

  meshfrac_test::run_meshfrac(meshfrac_test::tube_section_input(
    pressure, "elastic", n_periods * period, "fixed ends", 0));

  // Columns: time, step, dt, kinetic, internal, plastic, external, ...
  const auto  statistics = meshfrac_test::read_csv("result/statistics.csv");
  const auto &t = statistics[0], &kinetic = statistics[3],
             &internal = statistics[4], &plastic = statistics[5],
             &external = statistics[6];

  double peak = 0, max_plastic = 0;
  for (unsigned int i = 0; i < t.size(); ++i)
    {
      peak = std::max(
        {peak, kinetic[i], std::abs(internal[i]), std::abs(external[i])});
      max_plastic = std::max(max_plastic, std::abs(plastic[i]));
    }

  // Largest balance error over the run and over its two halves.
  const double half  = 0.5 * n_periods * period;
  double       worst = 0, worst_first = 0, worst_second = 0;
  for (unsigned int i = 0; i < t.size(); ++i)
    {
      const double error =
        std::abs(kinetic[i] + internal[i] - external[i]) / peak;
      worst = std::max(worst, error);
      if (t[i] <= half)
        worst_first = std::max(worst_first, error);
      else
        worst_second = std::max(worst_second, error);
    }
  const double simulated = t.empty() ? 0. : t.back();
  const double account = meshfrac_test::largest_account_error(statistics);

  log << std::fixed << std::setprecision(2)
      << "simulated time / breathing period: " << simulated / period << '\n'
      << "rows in statistics.csv more than 5000: "
      << (t.size() > 5000 ? "yes" : "no") << '\n'
      << std::setprecision(4)
      << "max |kinetic + internal - external| / peak energy: " << 100 * worst
      << "%\n"
      << "  over periods 0-5: " << 100 * worst_first
      << "%, over periods 5-10: " << 100 * worst_second << "%\n"
      << "plastic work / peak energy: " << 100 * max_plastic / peak << "%\n"
      << "max independent account error / peak energy: " << 100 * account
      << "%\n";
  std::cout << "energy error " << worst << " (first half " << worst_first
            << ", second half " << worst_second << "), peak energy " << peak
            << " J, " << t.size() << " rows\n";
  log.check(simulated >= n_periods * period * (1 - 1e-9),
            "10 breathing periods simulated");
  log.check(max_plastic == 0, "no plastic work (elastic model)");
  log.check(worst < 5e-3,
            "energy conserved to 0.5% of the peak energy over 10 periods");
  log.check(worst_second <= 1.5 * worst_first,
            "no drift: the error of periods 5-10 at most 1.5 x that of 0-5");
  log.check(account < 2.5e-3,
            "independent energy account to 0.25% of the peak energy");
  return log.status();
}
