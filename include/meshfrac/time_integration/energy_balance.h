#ifndef meshfrac_solvers_energy_balance_h
#define meshfrac_solvers_energy_balance_h

namespace meshfrac
{
  namespace TimeIntegration
  {
    /**
     * The energies of an explicit run. The internal energy is the work of the
     * internal forces, int_0^t f_int . du (stored elastic energy plus
     * dissipation: plastic work and the energy released by fracture); the
     * plastic work is the part of it dissipated by plastic flow. The external
     * work includes the initial kinetic energy (work put in at t = 0), so
     * that the balance is always kinetic + internal = external.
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
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
