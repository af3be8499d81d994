#ifndef meshfrac_loading_reflected_taylor_wave_pressure_h
#define meshfrac_loading_reflected_taylor_wave_pressure_h

#include <meshfrac/loading/gas_parameters.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/tabulated_pressure.h>
#include <meshfrac/loading/taylor_wave_pressure.h>

namespace meshfrac
{
  namespace Loading
  {
    /// The cells of the detonation solver for Loading/Far end = closed [m]:
    /// the validation resolution of doc/detonation.md ("Grid study").
    constexpr double reflection_cell_size = 0.5e-3;



    /**
     * The Taylor wave of a detonation ignited at x = 0 in a tube closed at
     * its far end x = L (Loading/Far end = closed; doc/theory.md section
     * 5.5):
     *
     *     p(x, t) = p_TZ(x, t) + p_L(x, t) - p_2L(x, t) - p_out,
     *
     * p_TZ the closed-form wave of TaylorWavePressure, p_L and p_2L the wall
     * pressures that the reactive Euler solver (programmed burn, cells of
     * @p cell_size) computes in the closed tube of length L and in one of
     * length 2^k L that the front does not reach by the end time. The two
     * runs have the same cells, time steps and stations over [0, L], and
     * the gas ahead of a front stays at rest to the last bit, so they agree
     * exactly until the front reaches x = L: the load is then the
     * closed-form wave to the last bit, and after it the wave plus the
     * shock the far end reflects into it (the solver's difference, which
     * cancels the smearing of its front to first order).
     */
    class ReflectedTaylorWavePressure : public PressureHistory
    {
    public:
      /**
       * The wave of the gas @p gas in a tube of length @p tube_length
       * closed at both ends, minus @p outside_pressure [Pa], to
       * @p end_time [s]; both solver runs take place here (serial, a few
       * seconds per ms of simulated time on 0.5 mm cells).
       */
      ReflectedTaylorWavePressure(const GasParameters &gas,
                                  double               outside_pressure,
                                  double               tube_length,
                                  double               end_time,
                                  double               cell_size);

      double
      pressure(double x, double t) const override;

      void
      pressures(const dealii::ArrayView<const double> &x,
                double                                 t,
                const dealii::ArrayView<double>       &p) const override;

    private:
      TaylorWavePressure incident;
      TabulatedPressure  closed_tube;
      TabulatedPressure  long_tube;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
