// Sod's shock tube (no reaction, gamma = 1.4 on both sides) with the
// reactive Euler solver against the exact Riemann solution (Toro, Riemann
// Solvers and Numerical Methods, 3rd ed., chapter 4; p* by Newton on the
// pressure function). Tube [0, 1], diaphragm at 0.5, t = 0.2: no wave reaches
// the closed ends (rarefaction head at 0.263, shock at 0.850).
//
// Tolerances: the solution has a shock, a contact and rarefaction corners, so
// the L1 error of a TVD second-order scheme converges at first order at best
// (about h^(2/3) through the contact). This scheme (MUSCL-HLLC, van Leer,
// SSP-RK3) gives an L1 density error of 1.6e-3 on 400 cells; a first-order
// Godunov scheme gives about 5e-3 there, so the bound 2.5e-3 catches a loss of
// the second-order reconstruction, and the observed order from 200 to 800
// cells must exceed 0.6. The exact p* (0.30313) and u* (0.92745) must be met
// by the numerical plateau to 0.2% at 800 cells (the plateau is constant, its
// computed value is within 1e-4 of the exact one).

#include "tests.h"

#include <cmath>
#include <meshfrac/loading/reactive_euler_solver.h>

namespace
{
  using meshfrac::Loading::GasState;

  /// Exact solution of the Riemann problem for one gamma.
  class ExactRiemann
  {
  public:
    ExactRiemann(const GasState &left,
                 const GasState &right,
                 const double    gamma)
      : L(left)
      , R(right)
      , g(gamma)
    {
      double p = 0.5 * (L.pressure + R.pressure);
      for (unsigned int it = 0; it < 100; ++it)
        {
          const auto [fl, dfl] = pressure_function(p, L);
          const auto [fr, dfr] = pressure_function(p, R);
          const double dp = (fl + fr + R.velocity - L.velocity) / (dfl + dfr);
          p               = std::max(p - dp, 1e-12);
          if (std::abs(dp) < 1e-15 * p)
            break;
        }
      p_star = p;
      u_star =
        0.5 * (L.velocity + R.velocity) +
        0.5 * (pressure_function(p, R).first - pressure_function(p, L).first);
    }

    double p_star, u_star;

    /// The state at x / t = s.
    GasState
    sample(const double s) const
    {
      // Mirror the right side onto the left so that one branch serves both.
      const bool      left_side = s < u_star;
      const double    sign      = left_side ? 1 : -1;
      const GasState &K         = left_side ? L : R;
      const double u_K = sign * K.velocity, u_s = sign * u_star, x = sign * s;
      const double c_K   = std::sqrt(g * K.pressure / K.density);
      const double ratio = p_star / K.pressure;
      if (p_star > K.pressure)
        {
          const double S = u_K - c_K * std::sqrt((g + 1) / (2 * g) * ratio +
                                                 (g - 1) / (2 * g));
          if (x < S)
            return K;
          const double q = (g - 1) / (g + 1);
          return {K.density * (ratio + q) / (q * ratio + 1),
                  sign * u_s,
                  p_star,
                  1};
        }
      const double c_s = c_K * std::pow(ratio, (g - 1) / (2 * g));
      if (x < u_K - c_K)
        return K;
      if (x > u_s - c_s)
        return {K.density * std::pow(ratio, 1 / g), sign * u_s, p_star, 1};
      const double u = 2 / (g + 1) * (c_K + (g - 1) / 2 * u_K + x);
      const double c = 2 / (g + 1) * (c_K + (g - 1) / 2 * (u_K - x));
      return {K.density * std::pow(c / c_K, 2 / (g - 1)),
              sign * u,
              K.pressure * std::pow(c / c_K, 2 * g / (g - 1)),
              1};
    }

  private:
    /// f_K(p) and its derivative (Toro eq. 4.6, 4.37).
    std::pair<double, double>
    pressure_function(const double p, const GasState &K) const
    {
      const double c = std::sqrt(g * K.pressure / K.density);
      if (p > K.pressure)
        {
          const double A    = 2 / ((g + 1) * K.density),
                       B    = (g - 1) / (g + 1) * K.pressure;
          const double root = std::sqrt(A / (p + B));
          return {(p - K.pressure) * root,
                  root * (1 - 0.5 * (p - K.pressure) / (B + p))};
        }
      const double ratio = p / K.pressure;
      return {2 * c / (g - 1) * (std::pow(ratio, (g - 1) / (2 * g)) - 1),
              std::pow(ratio, -(g + 1) / (2 * g)) / (K.density * c)};
    }

    GasState L, R;
    double   g;
  };
} // namespace

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  // An inert gas with gamma = 1.4 for reactants and products alike.
  GasParameters air;
  air.reactant_gamma      = 1.4;
  air.product_gamma       = 1.4;
  air.reactant_molar_mass = 0.029;
  air.product_molar_mass  = 0.029;
  air.heat_release        = 0;
  const TwoGammaGas gas(air);

  const GasState     left{1, 0, 1, 1}, right{0.125, 0, 0.1, 1};
  const ExactRiemann exact(left, right, 1.4);
  log << "exact p* = " << exact.p_star << ", u* = " << exact.u_star << '\n';

  std::vector<double> errors;
  for (const unsigned int n : {200u, 400u, 800u})
    {
      EulerSettings settings;
      settings.length   = 1;
      settings.n_cells  = n;
      settings.cfl      = 0.5;
      settings.reaction = ReactionModel::none;
      ReactiveEulerSolver solver(gas, settings);
      solver.set_initial_state(
        [&](const double x) { return x < 0.5 ? left : right; });
      const double t_end = 0.2;
      while (solver.time() < t_end * (1 - 1e-14))
        solver.advance(t_end - solver.time());

      double l1 = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double x = solver.cell_centre(i);
          l1 += std::abs(solver.state(i).density -
                         exact.sample((x - 0.5) / t_end).density) *
                solver.cell_size();
        }
      // The plateau between the rarefaction tail (x = 0.486) and the shock
      // (x = 0.850), sampled at x = 0.62 (left of the contact at x = 0.685;
      // pressure and velocity are continuous across it anyway).
      const unsigned int i_plateau = static_cast<unsigned int>(0.62 * n);
      const double       plateau_p = solver.state(i_plateau).pressure;
      const double       plateau_u = solver.state(i_plateau).velocity;
      errors.push_back(l1);
      // L1 in units of 1e-3 (of the left density 1): numdiff's absolute
      // tolerance 1e-6 then compares all the printed digits.
      log << n << " cells: 1e3 L1(density error) = " << 1e3 * l1
          << ", p at x = 0.62: " << plateau_p << ", u: " << plateau_u
          << ", steps " << solver.n_steps() << '\n';
      if (n == 400)
        log.check(l1 < 2.5e-3, "L1 density error below 2.5e-3 at 400 cells");
      if (n == 800)
        log.check(std::abs(plateau_p / exact.p_star - 1) < 0.002 &&
                    std::abs(plateau_u / exact.u_star - 1) < 0.002,
                  "plateau p* and u* within 0.2% at 800 cells");
    }
  const double order = std::log2(errors[0] / errors[2]) / 2;
  log << "observed L1 order 200 -> 800 cells: " << order << '\n';
  log.check(order > 0.6, "observed order above 0.6");
  return log.status();
}
