#ifndef meshfrac_solvers_explicit_system_h
#define meshfrac_solvers_explicit_system_h

#include <deal.II/lac/la_parallel_vector.h>
#include <meshfrac/core/archive.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/time_integration/energy_balance.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /// The vector type of all explicit solvers (MPI-distributed, with ghosts).
    using DistributedVector =
      dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * A semi-discrete system M a = f_ext(t, u) - f_int(u, v) with a lumped
     * (diagonal) mass, as the central-difference integrator sees it. The EFG
     * solver and the shell solver implement it; tests implement it with
     * closed-form systems.
     */
    class ExplicitSystem
    {
    public:
      virtual ~ExplicitSystem() = default;

      /// Give @p vector the parallel layout of the degrees of freedom.
      virtual void
      initialize_vector(DistributedVector &vector) const = 0;

      /// The diagonal (lumped) mass matrix; zero entries mean "no mass".
      virtual const DistributedVector &
      lumped_mass() const = 0;

      /**
       * Compute the internal and external forces at time @p time for the
       * displacement @p displacement (reached by a step of length
       * @p time_step; 0 for the initial state) and velocity @p velocity. The
       * system updates its material state here: it is called exactly once
       * per step. Also returns, through @p plastic_work, the total plastic
       * work so far (0 for elastic systems).
       */
      virtual void
      compute_forces(double                   time,
                     double                   time_step,
                     const DistributedVector &displacement,
                     const DistributedVector &velocity,
                     DistributedVector       &internal_force,
                     DistributedVector       &external_force,
                     double                  &plastic_work) = 0;

      /// Set the constrained components of @p acceleration to their values.
      virtual void
      apply_constraints(DistributedVector &acceleration) const = 0;

      /// The largest stable time step for the current state.
      virtual double
      stable_time_step() const = 0;

      /// Set @p velocity (laid out by initialize_vector()) to the initial
      /// velocity; the default leaves it at zero (a system at rest).
      virtual void
      initial_velocity(DistributedVector &velocity) const
      {
        (void)velocity;
      }

      /**
       * The energies that the system holds, evaluated from its current
       * state and not from the work of its forces (the independent energy
       * account, doc/theory.md section 1.6). Collective.
       */
      virtual StateEnergy
      state_energy() const = 0;

      /**
       * Write or read the state that the system carries from step to step
       * (a checkpoint: material history, failed points, the displacement of
       * the last compute_forces()); the integrator's vectors are the
       * integrator's. The default, for systems that do not support
       * checkpoints, throws an InputError.
       */
      virtual void
      serialize(Archive &archive)
      {
        (void)archive;
        throw InputError("checkpoints are not available for this solver");
      }
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
