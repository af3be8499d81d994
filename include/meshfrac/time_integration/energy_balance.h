#ifndef meshfrac_solvers_energy_balance_h
#define meshfrac_solvers_energy_balance_h

#include <deal.II/base/mpi.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /**
     * The energies of a system's state, computed from the state alone (the
     * stresses, the spring stretches, the records of failure): the
     * independent account of doc/theory.md section 1.6, which compares
     * K + stored + W_p + separation with the external work. Unlike the work
     * of the internal forces it is not an identity of the time integration:
     * a stress update that does not derive from the stored energy breaks it.
     */
    struct StateEnergy
    {
      /// Recoverable energy [J]: the elastic energy of the material points
      /// and of the cohesive bonds, the stabilisation energy.
      double stored = 0;
      /// Energy that separation took out of the body [J]: the stored energy
      /// of the points and elements that failed (at failure) and the energy
      /// the cohesive bonds dissipated.
      double separation = 0;
    };

    /// The sum over the ranks of @p comm of their parts @p local. Collective.
    StateEnergy
    sum(const StateEnergy &local, MPI_Comm comm);



    /**
     * The energies of an explicit run. The internal energy is the work of the
     * internal forces, int_0^t f_int . du (stored elastic energy plus
     * dissipation: plastic work and the energy released by fracture); the
     * plastic work is the part of it dissipated by plastic flow. The external
     * work includes the initial kinetic energy (work put in at t = 0), so
     * that the balance is always kinetic + internal = external. With central
     * differences that balance holds for any force law (to a bounded shadow
     * term); the independent account (StateEnergy,
     * relative_account_error()) checks the force law itself.
     */
    struct EnergyBalance
    {
      /// Kinetic energy [J].
      double kinetic  = 0;
      /// Work of the internal forces [J].
      double internal = 0;
      /// Plastic work: the part of the internal energy dissipated by plastic
      /// flow [J].
      double plastic  = 0;
      /// External work, including the initial kinetic energy [J].
      double external = 0;
      /// The largest of |kinetic|, |internal|, |external| so far.
      double peak = 0;
      /// The state's energies at the last statistics row (set by the explicit
      /// loop, not by the integrator).
      StateEnergy state;

      /// Include the current energies in the peak.
      void
      update_peak();

      /**
       * |kinetic + internal - external| relative to the peak energy of the
       * run (0 while all energies have been zero). Relative to the current
       * energies the measure would be meaningless whenever they all pass
       * near zero (each period of a breathing tube).
       */
      double
      relative_error() const;

      /**
       * The stored energy, internal minus plastic work, relative to the peak
       * energy. An unstable leapfrog run keeps the balance (the works follow
       * the motion) but its internal forces do negative work, so a clearly
       * negative value flags it.
       */
      double
      relative_stored_energy() const;

      /**
       * The error of the independent account,
       * |kinetic + stored + plastic + separation - external| / peak, with the
       * stored and separation energies of #state.
       */
      double
      relative_account_error() const;
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
