#ifndef meshfrac_loading_taylor_zeldovich_h
#define meshfrac_loading_taylor_zeldovich_h

#include <meshfrac/loading/two_gamma_gas.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * The Taylor-Zeldovich similarity flow behind a CJ detonation started at
     * the closed end x = 0 of a tube at t = 0 (doc/theory.md section 5.3): the
     * gas at rest ahead of the front x > U_CJ t, a centred expansion fan
     * c3 t <= x <= U_CJ t in which
     *
     *   u = 2/(gamma+1) (x/t - c3),   c = c3 + (gamma-1)/(gamma+1) (x/t - c3),
     *   p = p3 (c/c3)^(2 gamma/(gamma-1)),
     *
     * and the plateau at rest, p = p3, for x < c3 t. gamma is the products'
     * gamma2. An infinitely long tube: the reflection at a far end is not
     * part of this solution.
     */
    class TaylorZeldovich
    {
    public:
      /// The flow behind the detonation with the CJ state @p cj.
      explicit TaylorZeldovich(const CJState &cj);

      /// The pressure at distance @p x from the ignition end at time @p t.
      double
      pressure(double x, double t) const;

      /// The gas velocity at (@p x, @p t).
      double
      velocity(double x, double t) const;

      /// The CJ state the flow is built on.
      const CJState &
      cj_state() const;

    private:
      /// c/c3 at (x, t) (1 ahead of the front, where the ratio is unused).
      double
      sound_speed_ratio(double x, double t) const;

      CJState cj;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
