#ifndef meshfrac_loading_taylor_wave_pressure_h
#define meshfrac_loading_taylor_wave_pressure_h

#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/taylor_zeldovich.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * The Taylor-Zeldovich wall pressure of a CJ detonation ignited at x = 0
     * at t = 0 (an infinitely long tube: no reflection at the far end),
     * minus the pressure outside the tube.
     */
    class TaylorWavePressure : public PressureHistory
    {
    public:
      /// The wave of the CJ state @p cj, minus @p outside_pressure [Pa].
      TaylorWavePressure(const CJState &cj, double outside_pressure);

      double
      pressure(double x, double t) const override;

    private:
      TaylorZeldovich flow;
      double          outside_pressure;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
