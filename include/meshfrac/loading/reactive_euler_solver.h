#ifndef meshfrac_loading_reactive_euler_solver_h
#define meshfrac_loading_reactive_euler_solver_h

#include <array>
#include <functional>
#include <meshfrac/core/archive.h>
#include <meshfrac/loading/two_gamma_gas.h>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * Primitive state of the gas: density, velocity, pressure and the
     * reactant mass fraction Y (1 = unburnt, 0 = products).
     */
    struct GasState
    {
      /// Density rho [kg/m^3].
      double density;
      /// Velocity u along the tube [m/s].
      double velocity;
      /// Pressure p [Pa].
      double pressure;
      /// Reactant mass fraction Y.
      double reactant_fraction;
    };



    /// Slope limiter of the MUSCL reconstruction.
    enum class Limiter
    {
      /// The minmod limiter.
      minmod,
      /// Van Leer's limiter.
      van_leer,
      /// The monotonized central limiter.
      monotonized_central
    };

    /// Parse "minmod", "van Leer" or "monotonized central".
    Limiter
    parse_limiter(const std::string &name);



    /// How the reactants become products.
    enum class ReactionModel
    {
      /// No reaction (inert gas: shock tubes).
      none,
      /**
       * Programmed burn: the reactant fraction of a cell with centre x is
       * held at or below clamp(1 + (x - D t) / (w dx), 0, 1), a burn front
       * moving at the prescribed speed D (= U_CJ) from x = 0 with a burn
       * zone w cells wide. It fixes the front speed and, because D is the
       * speed whose Rayleigh line touches the products' Hugoniot, the CJ
       * state, on grids far coarser than the reaction zone.
       */
      programmed_burn,
      /**
       * One-step Arrhenius kinetics Psi = -k rho Y exp(-Ea rho / p)
       * (doc/theory.md section 5.4; Ea [J/kg], k [1/s]), integrated exactly
       * over a step at frozen temperature.
       */
      arrhenius
    };



    /**
     * Numerical and chemical settings of a ReactiveEulerSolver.
     */
    struct EulerSettings
    {
      /// Tube length [m]; the walls are at x = 0 and x = length.
      double length = 0.914;
      /// Number of finite volumes.
      unsigned int n_cells = 1828;
      /// dt = CFL dx / max(|u| + c).
      double  cfl     = 0.5;
      /// Slope limiter of the MUSCL reconstruction.
      Limiter limiter = Limiter::van_leer;
      /// Third-order SSP Runge-Kutta if true, else second-order (Heun).
      bool          third_order_time = true;
      /// How the reactants become products.
      ReactionModel reaction         = ReactionModel::programmed_burn;
      /// Programmed burn: front speed D [m/s].
      double burn_speed = 0;
      /// Programmed burn: width of the burn zone [cells].
      double burn_width = 4;
      /// Arrhenius: pre-exponential factor k [1/s].
      double pre_exponential_factor = 0;
      /// Arrhenius: activation energy Ea [J/kg].
      double activation_energy = 0;
      /// Venting (set_vent_areas()): the tube's cross-section S [m^2].
      double cross_section = 0;
      /// Venting: the discharge coefficient C_d of the openings.
      double discharge_coefficient = 1;
      /// Venting: the pressure outside the tube [Pa].
      double outside_pressure = 0;
    };



    /**
     * The mass flux [kg/(m^2 s)] of gas of density @p density, pressure
     * @p pressure, sound speed @p sound_speed and ratio of specific heats
     * @p gamma through an ideal nozzle into @p outside_pressure
     * (doc/theory.md section 5.6): rho c (2/(gamma+1))^((gamma+1)/(2(gamma-1)))
     * when choked, rho c sqrt(2/(gamma-1) (r^(2/gamma) - r^((gamma+1)/gamma)))
     * for a pressure ratio r = p_out/p above the critical one, 0 for r >= 1.
     */
    double
    nozzle_mass_flux(double density,
                     double pressure,
                     double sound_speed,
                     double gamma,
                     double outside_pressure);



    /**
     * Finite-volume solver of the 1D reactive Euler equations
     *
     *   d/dt (rho, rho u, rho E, rho Y) + d/dx (rho u, rho u^2 + p,
     *   u (rho E + p), rho u Y) = (0, 0, 0, Psi)
     *
     * for the TwoGammaGas in a closed rigid tube (reflecting walls at both
     * ends). E includes the chemical energy Y q, so the reaction only moves
     * rho Y and the total energy is conserved exactly.
     *
     * Discretisation: MUSCL reconstruction of (rho, u, p, Y) with a TVD
     * limiter, HLLC fluxes with Einfeldt's wave-speed bounds, SSP
     * Runge-Kutta (3 or 2 stages), the reaction split off after the step.
     * Positivity: a cell whose reconstructed face density or pressure would
     * not be positive falls back to first order (HLLC is positivity
     * preserving at first order for these wave speeds); a state that still
     * loses positivity or becomes NaN stops the run with an exception that
     * names the cell, the position, the time and the step.
     *
     * At a wall the mass, energy and species fluxes are exactly zero and
     * the momentum flux is the HLLC star pressure of the mirrored state, so
     * the totals of mass and energy change by round-off only.
     *
     * Venting (doc/theory.md section 5.6): where the wall has openings of
     * area a_i per unit length (set_vent_areas()), gas leaves cell i
     * through them as through an ideal nozzle of area C_d a_i dx into the
     * outside pressure: the source -(C_d a_i / S) m'' (1, u, H, Y) in the
     * equations of mass, momentum, energy and species, m'' the
     * nozzle_mass_flux() of the cell's state, H = (rho E + p) / rho the
     * total enthalpy the gas carries out (and its axial momentum u); the
     * gas that stays expands isentropically.
     */
    class ReactiveEulerSolver
    {
    public:
      /// A solver for @p gas with @p settings (both copied); set the cells
      /// with set_initial_state().
      ReactiveEulerSolver(const TwoGammaGas   &gas,
                          const EulerSettings &settings);

      /// Set the state of each cell from its centre: state(x).
      void
      set_initial_state(const std::function<GasState(double)> &state);

      /**
       * Advance by one step of the stable size, or of @p max_dt if that is
       * smaller. Returns the step taken. Throws std::runtime_error if the
       * solution loses positivity.
       */
      double
      advance(double max_dt);

      /**
       * The openings of the wall from now on: @p area_per_length[i] [m]
       * the open area per unit length over cell i (empty: none). Needs
       * EulerSettings::cross_section > 0.
       */
      void
      set_vent_areas(const std::vector<double> &area_per_length);

      /// The mass per unit cross-section that has left through the openings
      /// [kg/m^2].
      double
      vented_mass() const;

      /// Write or read the state (a checkpoint).
      void
      serialize(Archive &archive);

      /// The stable time step of the current state.
      double
      stable_time_step() const;

      /// Simulated time [s].
      double
      time() const;

      /// Number of steps taken.
      unsigned int
      n_steps() const;

      /// Number of cells.
      unsigned int
      n_cells() const;

      /// Cell size [m].
      double
      cell_size() const;

      /// Centre of cell @p i [m].
      double
      cell_centre(unsigned int i) const;

      /// Primitive state of cell @p i.
      GasState
      state(unsigned int i) const;

      /**
       * The pressure at the wall at axial position @p x: linear
       * interpolation between cell centres, the cell value within half a
       * cell of a tube end.
       */
      double
      wall_pressure(double x) const;

      /// Sum of rho dx (mass per unit cross-section) [kg/m^2].
      double
      total_mass() const;

      /// Sum of rho E dx (total energy per unit cross-section) [J/m^2].
      double
      total_energy() const;

      /// The gas model.
      const TwoGammaGas &
      gas_model() const;

    private:
      using Conserved = std::array<double, 4>;

      /// L(U) = -(F_{i+1/2} - F_{i-1/2}) / dx.
      void
      compute_rate(const std::vector<Conserved> &U,
                   std::vector<Conserved>       &rate);

      /// The reaction over a step ending at time t_end.
      void
      react(double dt, double t_end);

      /// Throw if a cell of @p U has a non-positive density or pressure.
      void
      check_state(const std::vector<Conserved> &U, const char *stage) const;

      /// Sum of component @p component of the conserved state times dx.
      double
      integral(unsigned int component) const;

      GasState
      to_primitive(const Conserved &u) const;

      Conserved
      to_conserved(const GasState &w) const;

      TwoGammaGas   gas;
      EulerSettings settings;
      double        dx;
      double        current_time = 0;
      unsigned int  steps        = 0;

      std::vector<Conserved> solution, stage_1, stage_2, rate;
      /// The open area per unit length of each cell [m] (empty: none).
      std::vector<double> vent_area;
      /// total_mass() of the initial state [kg/m^2].
      double initial_mass = 0;
      // Scratch of compute_rate: primitives with two ghost cells per side,
      // their limited slopes and the face fluxes.
      std::vector<GasState>  primitive;
      std::vector<GasState>  slope;
      std::vector<Conserved> flux;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
