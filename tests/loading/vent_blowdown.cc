// Venting (Loading/Venting; doc/theory.md section 5.6) in the reactive Euler
// solver and in the closed tube's load.
//
// 1. Blowdown: burnt gas at rest in a closed 0.1 m tube (the products of the
//    180 kPa ethylene-oxygen detonation at the Taylor plateau, 2.3 MPa and
//    3500 K) with an opening of a per unit length everywhere (a / S = 4 /m,
//    C_d = 0.8) into 101325 Pa. The state stays uniform and at rest, and the
//    gas that stays expands isentropically; while the outflow is choked
//    (p_out / p below (2 / (gamma + 1))^(gamma / (gamma - 1))) the pressure
//    follows the closed form
//
//      p / p0 = (1 + (gamma - 1) / 2 K t)^(-2 gamma / (gamma - 1)),
//      K = C_d (a / S) c0 (2 / (gamma + 1))^((gamma + 1) / (2 (gamma - 1))),
//
//    and it checks to 1e-6 relative: the only error is the Runge-Kutta
//    truncation, (dt K)^3 per step with dt K about 0.002 here. The vented
//    mass is the initial minus the remaining mass (the walls let none
//    through). After the outflow turns subsonic the pressure falls to the
//    outside pressure, never below.
// 2. The closed tube's load with venting but no openings is the load without
//    venting to the last bit; with the wall opened over 10 mm at mid-length
//    once the front has passed it, the pressure there falls below the
//    unvented load by about the drop of linear acoustics, gamma C_d phi A /
//    (2 S) (within a factor 2: the flow of the Taylor wave and the finite
//    amplitude), and gas leaves only through the openings.
// 3. Restart: the vented load written to a checkpoint half-way and read
//    into a new one goes on to the same pressures, to the last bit.

#include "tests.h"

#include <cmath>
#include <meshfrac/core/archive.h>
#include <meshfrac/loading/reactive_euler_solver.h>
#include <meshfrac/loading/reflected_taylor_wave_pressure.h>
#include <meshfrac/loading/two_gamma_gas.h>
#include <sstream>

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;

  GasParameters gas_parameters;
  gas_parameters.initial_pressure = 180e3;
  const TwoGammaGas gas(gas_parameters);
  const double      outside = 101325;

  // 1. Blowdown.
  {
    EulerSettings settings;
    settings.length                = 0.1;
    settings.n_cells               = 20;
    settings.reaction              = ReactionModel::none;
    settings.cross_section         = 1.2e-3;
    settings.discharge_coefficient = 0.8;
    settings.outside_pressure      = outside;
    ReactiveEulerSolver solver(gas, settings);
    const double        p0 = 2.3e6, T0 = 3500;
    const double        rho0 = p0 / (gas.gas_constant(0) * T0);
    solver.set_initial_state([&](double) { return GasState{rho0, 0, p0, 0}; });
    const double a = 4 * settings.cross_section;
    solver.set_vent_areas(std::vector<double>(settings.n_cells, a));

    const double g  = gas.gamma(0);
    const double c0 = gas.sound_speed(rho0, p0, 0);
    const double K  = settings.discharge_coefficient * a /
                     settings.cross_section * c0 *
                     std::pow(2 / (g + 1), (g + 1) / (2 * (g - 1)));
    const double critical = std::pow(2 / (g + 1), g / (g - 1));
    const auto   exact    = [&](const double t) {
      return p0 * std::pow(1 + 0.5 * (g - 1) * K * t, -2 * g / (g - 1));
    };
    double       worst = 0, worst_velocity = 0, worst_spread = 0;
    unsigned int n_compared = 0;
    while (outside / solver.state(0).pressure < critical)
      {
        solver.advance(1);
        for (unsigned int i = 0; i < settings.n_cells; ++i)
          {
            const GasState w = solver.state(i);
            worst_velocity   = std::max(worst_velocity, std::abs(w.velocity));
            worst_spread =
              std::max(worst_spread,
                       std::abs(w.pressure / solver.state(0).pressure - 1));
          }
        if (outside / solver.state(0).pressure < critical)
          {
            worst =
              std::max(worst,
                       std::abs(
                         solver.state(0).pressure / exact(solver.time()) - 1));
            ++n_compared;
          }
      }
    const double choked_until = solver.time();
    log << "gamma " << std::setprecision(4) << g << ", choked for "
        << choked_until * 1e6 << " us (" << n_compared << " steps)\n";
    log.check(worst < 1e-6, "choked blowdown: the closed-form pressure");
    log.check(worst_velocity < 1e-9 && worst_spread < 1e-12,
              "the gas stays uniform and at rest");
    const double mass_lost = (rho0 - solver.state(0).density) * 0.1;
    log.check(std::abs(solver.vented_mass() / mass_lost - 1) < 1e-9,
              "the vented mass is the mass lost");
    double lowest = solver.state(0).pressure;
    while (solver.time() < choked_until + 20 / K)
      {
        solver.advance(1);
        lowest = std::min(lowest, solver.state(0).pressure);
      }
    // The subsonic flux vanishes like sqrt(1 - p_out / p): p reaches p_out
    // in a finite time, and the last step before the flow stops passes it
    // by at most dt dp/dt, below 1e-4 p_out here.
    log.check(lowest >= (1 - 1e-4) * outside &&
                solver.state(0).pressure < 1.01 * outside,
              "subsonic outflow brings the gas down to the outside pressure");
  }

  // 2. The closed tube's load.
  {
    const double L = 0.3, end_time = 0.5 * 0.3 / 2400 + 80e-6;
    const ReflectedTaylorWavePressure plain(
      gas_parameters, outside, L, end_time, reflection_cell_size);
    const ReflectedTaylorWavePressure::Venting venting{1.23e-3, 0.8};
    const double                area = 0.25 * venting.cross_section;
    ReflectedTaylorWavePressure closed(
      gas_parameters, outside, L, end_time, reflection_cell_size, venting);
    ReflectedTaylorWavePressure vented(
      gas_parameters, outside, L, end_time, reflection_cell_size, venting);

    const double U =
      TwoGammaGas(gas_parameters).chapman_jouguet().detonation_speed;
    const double t_open   = 0.5 * L / U + 10e-6;
    unsigned int n_points = 0, n_different = 0;
    double       lowest_ratio = 1;
    std::stringstream checkpoint;
    double            t_checkpoint = 0;
    for (double t = 0; t <= end_time; t += 0.25e-6)
      {
        closed.prepare(t);
        vented.prepare(t);
        if (t_checkpoint == 0 && t >= t_open + 20e-6)
          {
            t_checkpoint = t;
            meshfrac::Archive out(static_cast<std::ostream &>(checkpoint));
            vented.serialize(out);
          }
        if (t >= t_open)
          vented.set_openings(
            {{0.5 * L - 2.5e-3, 0.5 * area}, {0.5 * L + 2.5e-3, 0.5 * area}});
        for (double x = 0; x <= L; x += 0.37e-3)
          {
            ++n_points;
            n_different += closed.pressure(x, t) != plain.pressure(x, t);
          }
        if (t <= t_open + 60e-6)
          lowest_ratio = std::min(lowest_ratio,
                                  (vented.pressure(0.5 * L, t) + outside) /
                                    (plain.pressure(0.5 * L, t) + outside));
      }
    log << "points: " << n_points << ", different: " << n_different << '\n';
    log.check(n_different == 0,
              "with venting but no openings: the unvented load exactly");
    // Linear acoustics: a sink of mass flow C_d A rho c phi in gas at rest
    // sends rarefactions both ways that lower the pressure at it by
    // c / (2 S) times the flow, gamma C_d phi A / (2 S) of p; the Taylor
    // wave's flow and the finite amplitude change that by tens of percent.
    const double g        = gas.gamma(0);
    const double phi      = std::pow(2 / (g + 1), (g + 1) / (2 * (g - 1)));
    const double acoustic = g * venting.discharge_coefficient * phi * area /
                            (2 * venting.cross_section);
    log << "the largest drop of the pressure at the opening within 60 us: "
        << std::setprecision(3) << 1 - lowest_ratio
        << "; linear acoustics: " << acoustic << '\n';
    log.check(1 - lowest_ratio > 0.5 * acoustic &&
                1 - lowest_ratio < 2 * acoustic,
              "an opening unloads the wall next to it as a sink does");
    const double gas_mass =
      TwoGammaGas(gas_parameters).initial_density() * venting.cross_section * L;
    log << "vented mass " << std::setprecision(2)
        << vented.vented_mass() / gas_mass << " of the tube's gas\n";
    log.check(vented.vented_mass() > 0.01 * gas_mass &&
                std::abs(closed.vented_mass()) < 1e-12 * gas_mass,
              "gas leaves only through openings");

    // 3. The restart (the openings of the last update are part of the
    // state).
    ReflectedTaylorWavePressure restarted(
      gas_parameters, outside, L, end_time, reflection_cell_size, venting);
    meshfrac::Archive in(static_cast<std::istream &>(checkpoint));
    restarted.serialize(in);
    ReflectedTaylorWavePressure again(
      gas_parameters, outside, L, end_time, reflection_cell_size, venting);
    unsigned int n_restart_different = 0;
    for (double t = 0; t <= end_time; t += 0.25e-6)
      {
        again.prepare(t);
        if (t >= t_open)
          again.set_openings(
            {{0.5 * L - 2.5e-3, 0.5 * area}, {0.5 * L + 2.5e-3, 0.5 * area}});
        if (t > t_checkpoint)
          {
            restarted.prepare(t);
            for (double x = 0; x <= L; x += 0.37e-3)
              n_restart_different +=
                restarted.pressure(x, t) != again.pressure(x, t);
          }
      }
    log.check(n_restart_different == 0,
              "the restarted vented load goes on as the uninterrupted one");
  }
  return log.status();
}
