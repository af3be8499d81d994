#ifndef meshfrac_solvers_central_difference_h
#define meshfrac_solvers_central_difference_h

#include <functional>
#include <meshfrac/time_integration/energy_balance.h>
#include <meshfrac/time_integration/explicit_system.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /**
     * The explicit central-difference (leapfrog, in velocity-Verlet form)
     * integrator:
     *   v_{n+1/2} = v_n + dt/2 a_n,  u_{n+1} = u_n + dt v_{n+1/2},
     *   a_{n+1} = M^-1 (f_ext(t_{n+1}, u_{n+1}) - f_int(u_{n+1})),
     *   v_{n+1} = v_{n+1/2} + dt/2 a_{n+1},
     * with dt = Courant factor x the system's stable step, re-evaluated
     * every step and cut to land on the end time. Energies: the works of
     * f_int and f_ext by the trapezoidal rule over each displacement
     * increment, kinetic energy 1/2 v M v at full steps.
     *
     * The run stops with a diagnostic (std::runtime_error) when a value is
     * not finite or, after the first unchecked_steps steps, when the energy
     * balance error relative to the peak energy (EnergyBalance) exceeds the
     * limit or the stored energy is negative beyond it.
     */
    class CentralDifference
    {
    public:
      /// What the integrator needs to know.
      struct Settings
      {
        /// The end of the simulated time [s].
        double end_time = 0;
        /// dt = this factor x ExplicitSystem::stable_time_step().
        double courant_factor = 0.5;
        /// Stop when EnergyBalance::relative_error() exceeds this.
        double energy_error_limit = 0.05;
        /// Steps at the start that the energy check skips.
        unsigned int unchecked_steps = 20;
      };

      /// The state after a step, for observers (output, progress).
      struct StepInfo
      {
        /// Number of the step (0: the initial state).
        unsigned int step;
        /// The time after the step [s].
        double time;
        /// The size of the step (0 for step 0) [s].
        double time_step;
        /// The energies after the step.
        const EnergyBalance &energy;
        /// The displacement after the step.
        const DistributedVector &displacement;
        /// The velocity after the step.
        const DistributedVector &velocity;
      };

      /// The integrator of @p system (which must outlive it) with
      /// @p settings.
      CentralDifference(ExplicitSystem &system, const Settings &settings);

      /**
       * Compute the initial forces and call @p observer for step 0, then
       * advance to the end time calling @p observer after every step.
       */
      void
      run(const std::function<void(const StepInfo &)> &observer);

      /**
       * Write or read the integrator's state after a step (a checkpoint):
       * displacement, velocity, acceleration, forces, energies, time and
       * step number. After loading, run() goes on from that step without
       * recomputing the initial state.
       */
      void
      serialize(Archive &archive);

      /// The time reached [s].
      double
      time_reached() const
      {
        return time;
      }

      /// Number of steps taken.
      unsigned int
      n_steps() const
      {
        return step;
      }

    private:
      /// a = M^-1 (f_ext - f_int), constrained; zero where there is no mass.
      void
      compute_acceleration();

      /// 1/2 v M v (collective).
      double
      kinetic_energy() const;

      /// Throw if the state is not finite or the energy balance is broken.
      void
      check_stability() const;

      ExplicitSystem   &system;
      const Settings    settings;
      DistributedVector u, v, a, f_int, f_ext, f_int_old, f_ext_old, du;
      EnergyBalance     energy;
      double            time = 0;
      unsigned int      step = 0;
      /// Whether the state was loaded from a checkpoint.
      bool resumed = false;
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
