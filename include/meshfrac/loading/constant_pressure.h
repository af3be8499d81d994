#ifndef meshfrac_loading_constant_pressure_h
#define meshfrac_loading_constant_pressure_h

#include <meshfrac/loading/pressure_history.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * A uniform pressure that grows linearly from 0 at t = 0 to its value at
     * t = ramp time and stays there (ramp time 0: suddenly applied at t = 0;
     * zero for t < 0).
     */
    class ConstantPressure : public PressureHistory
    {
    public:
      /// The value @p pressure [Pa], reached at @p ramp_time [s].
      ConstantPressure(double pressure, double ramp_time);

      double
      pressure(double x, double t) const override;

    private:
      double value;
      double ramp_time;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
