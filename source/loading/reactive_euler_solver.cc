#include <algorithm>
#include <cmath>
#include <meshfrac/core/input_error.h>
#include <meshfrac/loading/reactive_euler_solver.h>
#include <sstream>
#include <stdexcept>
#include <string>

namespace meshfrac
{
  namespace Loading
  {
    namespace
    {
      double
      limited_slope(const double  left,
                    const double  right,
                    const Limiter limiter)
      {
        if (left * right <= 0)
          return 0;
        switch (limiter)
          {
            case Limiter::minmod:
              return std::abs(left) < std::abs(right) ? left : right;
            case Limiter::van_leer:
              return 2 * left * right / (left + right);
            case Limiter::monotonized_central:
              {
                const double bound =
                  2 * std::min(std::abs(left), std::abs(right));
                const double value =
                  std::min(0.5 * std::abs(left + right), bound);
                return left > 0 ? value : -value;
              }
          }
        return 0;
      }



      /// Primitive state plus the quantities every flux needs.
      struct FaceState
      {
        double rho, u, p, Y, c, energy;
      };



      /**
       * HLLC flux (Toro, Riemann Solvers, 3rd ed., section 10.4) with the
       * wave-speed bounds of Einfeldt (HLLE): S_L = min(u_L - c_L, u~ - c~),
       * S_R = max(u_R + c_R, u~ + c~), Roe averages u~, c~ with Einfeldt's
       * correction of c~^2. Valid for any equation of state: the star states
       * use only rho, u, p and E.
       */
      void
      hllc_flux(const FaceState       &L,
                const FaceState       &R,
                std::array<double, 4> &F)
      {
        const double sl = std::sqrt(L.rho), sr = std::sqrt(R.rho);
        const double u_roe = (sl * L.u + sr * R.u) / (sl + sr);
        const double eta   = 0.5 * sl * sr / ((sl + sr) * (sl + sr));
        const double c_roe =
          std::sqrt((sl * L.c * L.c + sr * R.c * R.c) / (sl + sr) +
                    eta * (R.u - L.u) * (R.u - L.u));
        const double SL = std::min(L.u - L.c, u_roe - c_roe);
        const double SR = std::max(R.u + R.c, u_roe + c_roe);

        const double mL = L.rho * (SL - L.u), mR = R.rho * (SR - R.u);
        const double S_star =
          (R.p - L.p + L.rho * L.u * (SL - L.u) - R.rho * R.u * (SR - R.u)) /
          (mL - mR);

        const auto physical = [](const FaceState &s, std::array<double, 4> &f) {
          const double mass = s.rho * s.u;
          f = {{mass, mass * s.u + s.p, s.u * (s.energy + s.p), mass * s.Y}};
        };
        const auto star = [&F, S_star](const FaceState &s, const double S) {
          // F* = F + S (U* - U).
          const double m     = s.rho * (S - s.u);
          const double rho_s = m / (S - S_star);
          const double E_s =
            rho_s * (s.energy / s.rho + (S_star - s.u) * (S_star + s.p / m));
          const double mass = s.rho * s.u;
          F                 = {{mass + S * (rho_s - s.rho),
                                mass * s.u + s.p + S * (rho_s * S_star - mass),
                                s.u * (s.energy + s.p) + S * (E_s - s.energy),
                                mass * s.Y + S * (rho_s - s.rho) * s.Y}};
        };

        if (SL >= 0)
          physical(L, F);
        else if (SR <= 0)
          physical(R, F);
        else if (S_star >= 0)
          star(L, SL);
        else
          star(R, SR);
      }
    } // namespace



    double
    nozzle_mass_flux(const double density,
                     const double pressure,
                     const double sound_speed,
                     const double gamma,
                     const double outside_pressure)
    {
      const double r = outside_pressure / pressure;
      if (r >= 1)
        return 0;
      const double critical = std::pow(2 / (gamma + 1), gamma / (gamma - 1));
      if (r <= critical)
        return density * sound_speed *
               std::pow(2 / (gamma + 1), (gamma + 1) / (2 * (gamma - 1)));
      return density * sound_speed *
             std::sqrt(
               2 / (gamma - 1) *
               (std::pow(r, 2 / gamma) - std::pow(r, (gamma + 1) / gamma)));
    }



    Limiter
    parse_limiter(const std::string &name)
    {
      if (name == "minmod")
        return Limiter::minmod;
      if (name == "van Leer")
        return Limiter::van_leer;
      if (name == "monotonized central")
        return Limiter::monotonized_central;
      throw InputError("unknown limiter '" + name + "'");
    }



    ReactiveEulerSolver::ReactiveEulerSolver(const TwoGammaGas   &gas,
                                             const EulerSettings &settings)
      : gas(gas)
      , settings(settings)
      , dx(settings.length / settings.n_cells)
      , solution(settings.n_cells)
      , stage_1(settings.n_cells)
      , stage_2(settings.n_cells)
      , rate(settings.n_cells)
      , primitive(settings.n_cells + 4)
      , slope(settings.n_cells + 2)
      , flux(settings.n_cells + 1)
    {
      require_input(settings.n_cells >= 2, "the tube needs at least 2 cells");
    }



    void
    ReactiveEulerSolver::set_initial_state(
      const std::function<GasState(double)> &state)
    {
      for (unsigned int i = 0; i < n_cells(); ++i)
        solution[i] = to_conserved(state(cell_centre(i)));
      current_time = 0;
      steps        = 0;
      initial_mass = total_mass();
      check_state(solution, "initial state");
    }



    void
    ReactiveEulerSolver::set_vent_areas(
      const std::vector<double> &area_per_length)
    {
      require_input(area_per_length.empty() ||
                      area_per_length.size() == n_cells(),
                    "venting needs one open area per cell of the gas solver");
      require_input(area_per_length.empty() || settings.cross_section > 0,
                    "venting needs the tube's cross-section");
      vent_area = area_per_length;
    }



    double
    ReactiveEulerSolver::vented_mass() const
    {
      return initial_mass - total_mass();
    }



    void
    ReactiveEulerSolver::serialize(Archive &archive)
    {
      archive.section("ReactiveEulerSolver");
      archive &solution &current_time &steps &vent_area &initial_mass;
    }



    GasState
    ReactiveEulerSolver::to_primitive(const Conserved &U) const
    {
      GasState w;
      w.density           = U[0];
      w.velocity          = U[1] / U[0];
      w.reactant_fraction = std::clamp(U[3] / U[0], 0., 1.);
      const double e      = U[2] / U[0] - 0.5 * w.velocity * w.velocity;
      w.pressure          = gas.pressure(w.density, e, w.reactant_fraction);
      return w;
    }



    ReactiveEulerSolver::Conserved
    ReactiveEulerSolver::to_conserved(const GasState &w) const
    {
      const double e =
        gas.internal_energy(w.density, w.pressure, w.reactant_fraction);
      return {{w.density,
               w.density * w.velocity,
               w.density * (e + 0.5 * w.velocity * w.velocity),
               w.density * w.reactant_fraction}};
    }



    void
    ReactiveEulerSolver::compute_rate(const std::vector<Conserved> &U,
                                      std::vector<Conserved>       &L)
    {
      const unsigned int n = n_cells();
      // primitive[k] is cell k - 2; the ghosts mirror the cells next to the
      // wall (reflecting, rigid wall).
      for (unsigned int i = 0; i < n; ++i)
        primitive[i + 2] = to_primitive(U[i]);
      for (unsigned int g = 0; g < 2; ++g)
        {
          primitive[1 - g]     = primitive[2 + g];
          primitive[n + 2 + g] = primitive[n + 1 - g];
          primitive[1 - g].velocity *= -1;
          primitive[n + 2 + g].velocity *= -1;
        }

      // Limited slopes of the cells -1 .. n (slope[k] is cell k - 1).
      const Limiter limiter = settings.limiter;
      for (unsigned int k = 0; k < n + 2; ++k)
        {
          const GasState &a = primitive[k], &b = primitive[k + 1],
                         &c = primitive[k + 2];
          GasState s;
          s.density  = limited_slope(b.density - a.density,
                                    c.density - b.density,
                                    limiter);
          s.velocity = limited_slope(b.velocity - a.velocity,
                                     c.velocity - b.velocity,
                                     limiter);
          s.pressure = limited_slope(b.pressure - a.pressure,
                                     c.pressure - b.pressure,
                                     limiter);
          s.reactant_fraction =
            limited_slope(b.reactant_fraction - a.reactant_fraction,
                          c.reactant_fraction - b.reactant_fraction,
                          limiter);
          // Positivity: first order where a face value would not be positive.
          if (b.density - 0.5 * std::abs(s.density) <= 0 ||
              b.pressure - 0.5 * std::abs(s.pressure) <= 0)
            s = {0, 0, 0, 0};
          slope[k] = s;
        }

      const auto face_state =
        [this](const GasState &w, const GasState &s, const double side) {
          FaceState f;
          f.rho = w.density + side * 0.5 * s.density;
          f.u   = w.velocity + side * 0.5 * s.velocity;
          f.p   = w.pressure + side * 0.5 * s.pressure;
          f.Y   = w.reactant_fraction + side * 0.5 * s.reactant_fraction;
          f.c   = gas.sound_speed(f.rho, f.p, f.Y);
          f.energy =
            f.rho * (gas.internal_energy(f.rho, f.p, f.Y) + 0.5 * f.u * f.u);
          return f;
        };

      // Face j lies between cells j - 1 and j (face 0 and face n are walls).
      for (unsigned int j = 0; j <= n; ++j)
        {
          const FaceState left = face_state(primitive[j + 1], slope[j], +1);
          const FaceState right =
            face_state(primitive[j + 2], slope[j + 1], -1);
          hllc_flux(left, right, flux[j]);
        }
      // Rigid walls: nothing but momentum crosses them.
      for (const unsigned int j : {0u, n})
        {
          flux[j][0] = 0;
          flux[j][2] = 0;
          flux[j][3] = 0;
        }

      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int c = 0; c < 4; ++c)
          L[i][c] = (flux[i][c] - flux[i + 1][c]) / dx;

      // The outflow through the openings: mass, axial momentum, total
      // enthalpy and reactants leave with the nozzle's mass flux.
      for (unsigned int i = 0; i < vent_area.size(); ++i)
        if (vent_area[i] > 0)
          {
            const GasState &w = primitive[i + 2];
            const double    Y = w.reactant_fraction;
            const double    outflow =
              settings.discharge_coefficient * vent_area[i] /
              settings.cross_section *
              nozzle_mass_flux(w.density,
                               w.pressure,
                               gas.sound_speed(w.density, w.pressure, Y),
                               gas.gamma(Y),
                               settings.outside_pressure) /
              w.density;
            // outflow [1/s]: the fraction of the cell's gas that leaves per
            // unit time; the enthalpy is (rho E + p) per unit volume.
            L[i][0] -= outflow * U[i][0];
            L[i][1] -= outflow * U[i][1];
            L[i][2] -= outflow * (U[i][2] + w.pressure);
            L[i][3] -= outflow * U[i][3];
          }
    }



    double
    ReactiveEulerSolver::stable_time_step() const
    {
      double max_speed = 0;
      for (const Conserved &U : solution)
        {
          const GasState w = to_primitive(U);
          max_speed        = std::max(max_speed,
                               std::abs(w.velocity) +
                                 gas.sound_speed(w.density,
                                                 w.pressure,
                                                 w.reactant_fraction));
        }
      return settings.cfl * dx / max_speed;
    }



    double
    ReactiveEulerSolver::advance(const double max_dt)
    {
      const double       dt      = std::min(stable_time_step(), max_dt);
      const unsigned int n       = n_cells();
      const auto         combine = [n](std::vector<Conserved>       &target,
                               const double                  a,
                               const std::vector<Conserved> &U,
                               const double                  b,
                               const std::vector<Conserved> &V,
                               const std::vector<Conserved> &L,
                               const double                  dt_b) {
        // target = a U + b (V + dt L)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int c = 0; c < 4; ++c)
            target[i][c] = a * U[i][c] + b * (V[i][c] + dt_b * L[i][c]);
      };

      compute_rate(solution, rate);
      combine(stage_1, 0, solution, 1, solution, rate, dt);
      check_state(stage_1, "Runge-Kutta stage 1");
      compute_rate(stage_1, rate);
      if (settings.third_order_time)
        {
          combine(stage_2, 0.75, solution, 0.25, stage_1, rate, dt);
          check_state(stage_2, "Runge-Kutta stage 2");
          compute_rate(stage_2, rate);
          combine(solution, 1. / 3., solution, 2. / 3., stage_2, rate, dt);
        }
      else
        combine(solution, 0.5, solution, 0.5, stage_1, rate, dt);

      current_time += dt;
      ++steps;
      react(dt, current_time);
      check_state(solution, "end of step");
      return dt;
    }



    void
    ReactiveEulerSolver::react(const double dt, const double t_end)
    {
      switch (settings.reaction)
        {
          case ReactionModel::none:
            return;
          case ReactionModel::programmed_burn:
            {
              const double front = settings.burn_speed * t_end;
              const double width = settings.burn_width * dx;
              for (unsigned int i = 0; i < n_cells(); ++i)
                {
                  const double Y_max =
                    std::clamp(1 + (cell_centre(i) - front) / width, 0., 1.);
                  solution[i][3] =
                    std::min(solution[i][3], solution[i][0] * Y_max);
                }
              return;
            }
          case ReactionModel::arrhenius:
            for (Conserved &U : solution)
              {
                const GasState w = to_primitive(U);
                const double   k = settings.pre_exponential_factor *
                                 std::exp(-settings.activation_energy *
                                          w.density / w.pressure);
                U[3] *= std::exp(-k * dt);
              }
            return;
        }
    }



    void
    ReactiveEulerSolver::check_state(const std::vector<Conserved> &U,
                                     const char                   *stage) const
    {
      for (unsigned int i = 0; i < n_cells(); ++i)
        {
          const GasState w = to_primitive(U[i]);
          if (!(w.density > 0) || !(w.pressure > 0) || !std::isfinite(U[i][2]))
            {
              std::ostringstream message;
              message << "the gas solution became unphysical (density "
                      << w.density << " kg/m^3, pressure " << w.pressure
                      << " Pa) in cell " << i << " at x = " << cell_centre(i)
                      << " m";
              if (std::string(stage) == "initial state")
                message << " of the initial state";
              else
                message << ", " << stage << " of step " << steps + 1
                        << " (t = " << current_time
                        << " s): the run is unstable; reduce Numerics/CFL "
                           "number or use Numerics/Limiter = minmod";
              throw std::runtime_error(message.str());
            }
        }
    }



    double
    ReactiveEulerSolver::time() const
    {
      return current_time;
    }



    unsigned int
    ReactiveEulerSolver::n_steps() const
    {
      return steps;
    }



    unsigned int
    ReactiveEulerSolver::n_cells() const
    {
      return settings.n_cells;
    }



    double
    ReactiveEulerSolver::cell_size() const
    {
      return dx;
    }



    double
    ReactiveEulerSolver::cell_centre(const unsigned int i) const
    {
      return (i + 0.5) * dx;
    }



    GasState
    ReactiveEulerSolver::state(const unsigned int i) const
    {
      return to_primitive(solution[i]);
    }



    double
    ReactiveEulerSolver::wall_pressure(const double x) const
    {
      const double       s = std::clamp(x / dx - 0.5, 0., n_cells() - 1.);
      const unsigned int i =
        std::min(static_cast<unsigned int>(s), n_cells() - 2);
      const double w = s - i;
      return (1 - w) * state(i).pressure + w * state(i + 1).pressure;
    }



    double
    ReactiveEulerSolver::integral(const unsigned int component) const
    {
      double sum = 0;
      for (const Conserved &U : solution)
        sum += U[component];
      return sum * dx;
    }



    double
    ReactiveEulerSolver::total_mass() const
    {
      return integral(0);
    }



    double
    ReactiveEulerSolver::total_energy() const
    {
      return integral(2);
    }



    const TwoGammaGas &
    ReactiveEulerSolver::gas_model() const
    {
      return gas;
    }
  } // namespace Loading
} // namespace meshfrac
