// The reactive Euler solver with the programmed burn on the validation
// resolution (0.5 mm cells), a 0.3 m closed tube ignited at x = 0, to
// t = 100 us (front at 0.24 m, before it reaches the far end):
//
// - The front (where p crosses (p1 + P_CJ)/2) moves at U_CJ: the burn is
//   imposed at U_CJ, and a shock running ahead of it or lagging behind would
//   show in the fitted slope. 2% (the issue): the fit over 20..80% of the tube
//   has ~80 samples and a front located to a fraction of a cell (0.5 mm of
//   0.18 m of travel, 0.3%).
// - Behind the front the pressure follows the Taylor-Zeldovich profile: L1
//   difference over the expansion fan c3 t <= x <= U_CJ t below 5% of P_CJ.
//   The smeared front (burn zone 4 cells plus ~3 cells of shock capturing, of
//   a fan 0.12 m wide) accounts for ~1.5%; the start-up transient of the
//   burn at the closed end has decayed by then.
// - The closed-end plateau matches p3 within 2% (a uniform state at rest,
//   captured without smearing; the start-up transient is the only error).
// - Mass and energy are conserved to round-off: the wall fluxes are exactly
//   zero and the reaction only moves rho Y; ~1e3 steps of 600-term sums give
//   a drift of order 1e3 x 1e-16, bound 1e-12.

#include "tests.h"

#include <cmath>
#include <meshfrac/loading/detonation_run.h>
#include <meshfrac/loading/taylor_zeldovich.h>
#include <sstream>

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  DetonationParameters parameters;
  parameters.euler.length      = 0.3;
  parameters.euler.n_cells     = 600;
  parameters.end_time          = 1e-4;
  parameters.station_spacing   = 1e-3;
  parameters.output_interval   = 1e-6;
  parameters.plot              = false;
  parameters.progress_interval = 0;
  std::ostringstream     progress;
  const DetonationResult result = simulate_detonation(parameters, progress);
  const CJState         &cj     = result.cj;

  const double speed_error =
    result.measured_front_speed / cj.detonation_speed - 1;
  log << "U_CJ = " << cj.detonation_speed << " m/s, measured front speed "
      << result.measured_front_speed << " m/s (relative error [ppm] "
      << 1e6 * speed_error << ")\n";
  log.check(std::abs(speed_error) < 0.02, "front speed within 2% of U_CJ");

  const TaylorZeldovich flow(cj);
  const PressureTable  &table = result.table;
  const unsigned int    last  = table.times.size() - 1;
  const double          t     = table.times[last];
  double                l1    = 0;
  unsigned int          n     = 0;
  for (unsigned int j = 0; j < table.stations.size(); ++j)
    {
      const double x = table.stations[j];
      if (x >= cj.plateau_sound_speed * t && x <= cj.detonation_speed * t)
        {
          l1 += std::abs(table.pressure(last, j) - flow.pressure(x, t));
          ++n;
        }
    }
  l1 /= n * cj.pressure;
  log << "t = " << t << " s: L1 difference from Taylor-Zeldovich over the fan ("
      << n << " stations) = " << l1 << " P_CJ\n";
  log.check(l1 < 0.05, "Taylor-Zeldovich profile within 5% of P_CJ (L1)");

  const double plateau_error =
    result.plateau_pressure / cj.plateau_pressure - 1;
  log << "closed-end plateau " << result.plateau_pressure
      << " Pa, p3 = " << cj.plateau_pressure << " Pa (relative error [ppm] "
      << 1e6 * plateau_error << ")\n";
  log.check(std::abs(plateau_error) < 0.02,
            "closed-end plateau within 2% of p3");

  log << "relative change of mass "
      << (std::abs(result.mass_change) < 1e-12 ? "< 1e-12" : "TOO LARGE")
      << ", of energy "
      << (std::abs(result.energy_change) < 1e-12 ? "< 1e-12" : "TOO LARGE")
      << " after " << (result.n_steps > 500 ? "more than 500" : "too few")
      << " steps\n";
  log.check(std::abs(result.mass_change) < 1e-12 &&
              std::abs(result.energy_change) < 1e-12,
            "mass and energy conserved to round-off");
  return log.status();
}
