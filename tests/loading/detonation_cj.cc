// CJ state of the default two-gamma model of C2H4 + 3 O2 against the
// equilibrium values of doc/verification.md section 6.1 (GRI-Mech 3.0; also
// scripts/cj_equilibrium.py) at 100 and 180 kPa: U_CJ, P_CJ and T_CJ within
// 0.5% (the requirement). The default gamma2, W2 and q are the
// equilibrium fit at p1 (GasParameters::equilibrium_fit()), which
// reproduces the equilibrium of scripts/cj_equilibrium.py; that computation
// and the rows here differ by +0.03% to +0.08% (doc/detonation.md), so
// these errors are printed to 0.01%. p3/P_CJ and c3/U_CJ within 2%: the
// constant-gamma Taylor-Zeldovich plateau against the equilibrium
// isentrope's (p3/P_CJ -0.36% and -0.31%, c3/U_CJ +0.19% and +0.16%).
//
// Mathematical facts, to round-off (1e-12 relative): the computed state
// satisfies the Rankine-Hugoniot conditions (mass, momentum, energy flux
// through the front) and the CJ condition (products leave the front at their
// sound speed), and the Taylor-Zeldovich profile is continuous at both ends
// of the fan (P_CJ at x = U_CJ t, p3 at x = c3 t) with zero velocity in the
// plateau and the CJ particle velocity at the front.

#include "tests.h"

#include <cmath>
#include <iomanip>
#include <meshfrac/loading/taylor_zeldovich.h>
#include <meshfrac/loading/two_gamma_gas.h>

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  struct Reference
  {
    double p1, U, P, T, p3, c3_over_U;
  };
  for (const Reference &ref :
       {Reference{100e3, 2374, 3.378e6, 3934, 1.247e6, 0.507},
        Reference{180e3, 2402, 6.215e6, 4063, 2.290e6, 0.507}})
    {
      GasParameters parameters;
      parameters.initial_pressure = ref.p1;
      const TwoGammaGas gas(parameters);
      const CJState     cj = gas.chapman_jouguet();

      const double error_U = cj.detonation_speed / ref.U - 1;
      const double error_P = cj.pressure / ref.P - 1;
      const double error_T = cj.temperature / ref.T - 1;
      const double error_p3 =
        (cj.plateau_pressure / cj.pressure) / (ref.p3 / ref.P) - 1;
      const double error_c3 =
        (cj.plateau_sound_speed / cj.detonation_speed) / ref.c3_over_U - 1;
      log << std::fixed << std::setprecision(0) << "p1 = " << 1e-3 * ref.p1
          << std::setprecision(2) << " kPa: error in U_CJ " << 100 * error_U
          << "%, P_CJ "
          << 100 * error_P << "%, T_CJ " << 100 * error_T
          << "%\n  error in p3/P_CJ " << 100 * error_p3 << "%, c3/U_CJ "
          << 100 * error_c3 << "%\n";
      log.check(std::abs(error_U) < 0.005, "U_CJ within 0.5%");
      log.check(std::abs(error_P) < 0.005, "P_CJ within 0.5%");
      log.check(std::abs(error_T) < 0.005, "T_CJ within 0.5%");
      log.check(std::abs(error_p3) < 0.02, "p3/P_CJ within 2%");
      log.check(std::abs(error_c3) < 0.02, "c3/U_CJ within 2%");

      // Jump conditions in the frame of the front: w1 = U, w2 = U - u2.
      const double rho1 = cj.initial_density, p1 = cj.initial_pressure;
      const double U = cj.detonation_speed, w2 = U - cj.particle_velocity;
      const double rho2 = cj.density, p2 = cj.pressure;
      const double h1       = gas.internal_energy(rho1, p1, 1) + p1 / rho1;
      const double h2       = gas.internal_energy(rho2, p2, 0) + p2 / rho2;
      const double mass     = rho2 * w2 / (rho1 * U) - 1;
      const double momentum = (p2 + rho2 * w2 * w2) / (p1 + rho1 * U * U) - 1;
      const double energy   = (h2 + 0.5 * w2 * w2) / (h1 + 0.5 * U * U) - 1;
      const double sonic    = w2 / gas.sound_speed(rho2, p2, 0) - 1;
      const double T_eos    = gas.temperature(rho2, p2, 0) / cj.temperature - 1;
      log.check(std::abs(mass) < 1e-12 && std::abs(momentum) < 1e-12 &&
                  std::abs(energy) < 1e-12,
                "Rankine-Hugoniot conditions to round-off");
      log.check(std::abs(sonic) < 1e-12 && std::abs(T_eos) < 1e-12,
                "CJ condition w2 = c2 and equation of state to round-off");

      const TaylorZeldovich flow(cj);
      const double          t = 1e-4;
      log.check(std::abs(flow.pressure(U * t, t) / p2 - 1) < 1e-12 &&
                  std::abs(flow.pressure(cj.plateau_sound_speed * t, t) /
                             cj.plateau_pressure -
                           1) < 1e-12 &&
                  flow.pressure(0, t) == cj.plateau_pressure &&
                  flow.pressure(1.01 * U * t, t) == p1,
                "Taylor-Zeldovich pressure continuous at both ends of the fan");
      log.check(
        std::abs(flow.velocity(U * t, t) / cj.particle_velocity - 1) < 1e-12 &&
          flow.velocity(0.5 * cj.plateau_sound_speed * t, t) == 0,
        "Taylor-Zeldovich velocity: CJ value at the front, rest in the plateau");
    }
  return log.status();
}
