#ifndef meshfrac_solvers_energy_balance_h
#define meshfrac_solvers_energy_balance_h

namespace meshfrac
{
  namespace Solvers
  {
    /**
     * The energies of an explicit run. The internal energy is the work of the
     * internal forces, int_0^t f_int . du (stored elastic energy plus
     * dissipation); the plastic work is the part of it dissipated by plastic
     * flow. The balance is kinetic + internal = external.
     */
    struct EnergyBalance
    {
      double kinetic  = 0;
      double internal = 0;
      double plastic  = 0;
      double external = 0;

      /**
       * |kinetic + internal - external| relative to the largest of the three
       * (0 while they are all zero).
       */
      double
      relative_error() const;
    };
  } // namespace Solvers
} // namespace meshfrac

#endif
