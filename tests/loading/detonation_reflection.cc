// Loading/Far end = closed (ReflectedTaylorWavePressure, doc/theory.md
// section 5.5) for the 180 kPa ethylene-oxygen detonation in a 0.3 m tube,
// to 2 L / U_CJ:
// - until the front reaches the far end (U_CJ t < L - 10 mm) the load is the
//   closed-form Taylor wave of an open tube to the last bit, at every x: the
//   two solver runs it subtracts agree exactly ahead of the reflection;
// - the wall pressure at the far end after the front arrives peaks at the
//   pressure of the CJ state reflected from a rigid wall: the shock that
//   brings the products (P_CJ, rho_CJ, u_CJ) to rest, in closed form for
//   the products' gamma2 (Shepherd, Teodorczyk, Knystautas and Lee 1991:
//   p_R / P_CJ about 2.5), within 5%: the solver's 0.5 mm cells smear
//   the front over a few cells, in which the Taylor wave behind it falls by
//   about 1% and the incident peak is 2.5% short of P_CJ (doc/detonation.md,
//   "Grid study");
// - once reflected, the shock runs back upstream: at x = L / 2 the load
//   rises above the open tube's Taylor wave (by more than 50%), later than
//   the reflection (the shock is slower than U_CJ);
// - the batch evaluation over many points is the pointwise one exactly.

#include "tests.h"

#include <cmath>
#include <meshfrac/loading/gas_parameters.h>
#include <meshfrac/loading/reflected_taylor_wave_pressure.h>
#include <meshfrac/loading/two_gamma_gas.h>

namespace
{
  /**
   * The pressure behind the shock that brings the gas of pressure @p p,
   * density @p rho and velocity @p u (towards the wall) to rest at a rigid
   * wall, gamma @p gamma: the shock Hugoniot u = (p_R - p) sqrt(2 / (rho
   * ((gamma + 1) p_R + (gamma - 1) p))), solved by bisection.
   */
  double
  reflected_pressure(const double p,
                     const double rho,
                     const double u,
                     const double gamma)
  {
    const auto velocity_jump = [&](const double p_r) {
      return (p_r - p) *
             std::sqrt(2 / (rho * ((gamma + 1) * p_r + (gamma - 1) * p)));
    };
    double low = p, high = 100 * p;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double middle                      = 0.5 * (low + high);
        (velocity_jump(middle) < u ? low : high) = middle;
      }
    return 0.5 * (low + high);
  }
} // namespace



int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  GasParameters gas;
  gas.initial_pressure = 180e3;
  const CJState cj     = TwoGammaGas(gas).chapman_jouguet();
  const double  L = 0.3, U = cj.detonation_speed, end_time = 2 * L / U;
  const double  outside = 101325;
  const ReflectedTaylorWavePressure load(
    gas, outside, L, end_time, reflection_cell_size);
  const TaylorWavePressure open(cj, outside);

  // Ahead of the reflection: the open tube's wave to the last bit.
  unsigned int n_points = 0, n_different = 0;
  for (double t = 0; U * t < L - 0.01; t += 0.25e-6)
    for (double x = 0; x <= L; x += 0.37e-3)
      {
        ++n_points;
        n_different += load.pressure(x, t) != open.pressure(x, t);
      }
  log << "points before the front reaches x = L - 10 mm: " << n_points << '\n';
  log.check(n_points > 100000 && n_different == 0,
            "until then the load is the open tube's Taylor wave, bit for bit "
            "(" +
              std::to_string(n_different) + " points differ)");

  // The reflection at the far end.
  const double p_r =
    reflected_pressure(cj.pressure, cj.density, cj.particle_velocity, cj.gamma);
  double peak = 0;
  for (double t = L / U; t < L / U + 30e-6; t += 0.1e-6)
    peak = std::max(peak, load.pressure(L, t) + outside);
  log << "reflected CJ state: p_R / P_CJ = " << std::setprecision(3)
      << p_r / cj.pressure << "; wall pressure at the far end peaks at "
      << std::setprecision(2) << peak / p_r << " p_R\n";
  log.check(std::abs(p_r / cj.pressure - 2.5) < 0.1,
            "the reflected CJ state is at about 2.5 P_CJ");
  log.check(std::abs(peak / p_r - 1) < 0.05,
            "the far end's wall pressure peaks at p_R within 5%");

  // The reflected shock back at x = L / 2.
  double arrival = -1;
  for (double t = L / U; t <= end_time && arrival < 0; t += 0.1e-6)
    if (load.pressure(L / 2, t) + outside >
        1.5 * (open.pressure(L / 2, t) + outside))
      arrival = t;
  log << "the reflected shock reaches x = L / 2 at "
      << (arrival > 0 ? std::to_string(int(std::round(arrival * 1e6))) :
                        "no time")
      << " us (the front passed at " << int(std::round(L / 2 / U * 1e6))
      << " us, the far end at " << int(std::round(L / U * 1e6)) << " us)\n";
  log.check(arrival > L / U + 0.5 * L / U,
            "it gets there later than a shock at U_CJ would");

  std::vector<double> x, p(400);
  for (unsigned int i = 0; i < p.size(); ++i)
    x.push_back(L * i / (p.size() - 1.));
  unsigned int n_batch_different = 0;
  for (const double t : {0.3 * L / U, 1.2 * L / U, 1.9 * L / U})
    {
      load.pressures(dealii::make_array_view(x), t, dealii::make_array_view(p));
      for (unsigned int i = 0; i < x.size(); ++i)
        n_batch_different += p[i] != load.pressure(x[i], t);
    }
  log.check(n_batch_different == 0,
            "the batch evaluation is the pointwise one");
  return log.status();
}
