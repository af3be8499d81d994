// One-step Arrhenius kinetics (no programmed burn): a 10 mm driver of CJ
// products at rest initiates a detonation in the default C2H4 + 3 O2 gas that
// must run at the CJ speed of the two-gamma model once it is self-sustained.
// k = 1e8 1/s with Ea = 3e6 J/kg (Ea / (R1 T_vN) = 3.8, a stable detonation)
// gives an induction zone of ~0.2 mm behind the von Neumann spike: 2 cells of
// 0.1 mm, the heat release spread over ~10 (marginal, but the speed of a CJ
// detonation is fixed by the end state, not by the zone). The ZND solution
// travels at exactly U_CJ; the measured speed (fit over 40..160 mm, after the
// overdrive of the initiation has decayed: over 20..80 mm of a 0.1 m tube it
// is still 3% fast) may also differ by the front location error (a cell of
// 0.12 m of travel, 0.1%): 2% as for the programmed burn. Mass and energy are
// conserved to round-off as the reaction only converts rho Y.

#include "tests.h"

#include <cmath>
#include <meshfrac/loading/detonation_run.h>
#include <sstream>

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  DetonationParameters parameters;
  parameters.euler.length                 = 0.2;
  parameters.euler.n_cells                = 2000;
  parameters.euler.reaction               = ReactionModel::arrhenius;
  parameters.euler.pre_exponential_factor = 1e8;
  parameters.euler.activation_energy      = 3e6;
  parameters.ignition_length              = 0.01;
  parameters.end_time                     = 7e-5;
  parameters.station_spacing              = 1e-3;
  parameters.output_interval              = 5e-7;
  parameters.plot                         = false;
  parameters.progress_interval            = 0;
  std::ostringstream     progress;
  const DetonationResult result = simulate_detonation(parameters, progress);

  const double error =
    result.measured_front_speed / result.cj.detonation_speed - 1;
  log << "U_CJ = " << result.cj.detonation_speed
      << " m/s, Arrhenius front speed " << result.measured_front_speed
      << " m/s (relative error [ppm] " << 1e6 * error << ")\n";
  log.check(std::abs(error) < 0.02,
            "Arrhenius detonation speed within 2% of U_CJ");
  log.check(std::abs(result.mass_change) < 1e-12 &&
              std::abs(result.energy_change) < 1e-12,
            "mass and energy conserved to round-off");
  return log.status();
}
