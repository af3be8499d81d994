#ifndef meshfrac_loading_reflected_taylor_wave_pressure_h
#define meshfrac_loading_reflected_taylor_wave_pressure_h

#include <meshfrac/core/archive.h>
#include <meshfrac/loading/detonation_run.h>
#include <meshfrac/loading/gas_parameters.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/tabulated_pressure.h>
#include <meshfrac/loading/taylor_wave_pressure.h>
#include <optional>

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
     *
     * Venting (Loading/Venting = through cracks; doc/theory.md section
     * 5.6): the closed tube's run then goes on row by row as the structure
     * asks for its pressures (prepare()), with the openings of the wall
     * that set_openings() last gave as outflows (ReactiveEulerSolver), so
     * that p_L - p_2L carries the rarefaction of the gas leaving through
     * the cracks. Without openings the load is the same to the last bit as
     * without venting.
     */
    class ReflectedTaylorWavePressure : public PressureHistory
    {
    public:
      /// How the gas leaves through openings of the wall.
      struct Venting
      {
        /// The tube's inner cross-section [m^2].
        double cross_section;
        /// The discharge coefficient C_d of the openings.
        double discharge_coefficient;
      };

      /**
       * The wave of the gas @p gas in a tube of length @p tube_length
       * closed at both ends, minus @p outside_pressure [Pa], to
       * @p end_time [s]; both solver runs take place here (serial, a few
       * seconds per ms of simulated time on 0.5 mm cells), or with
       * @p venting through openings of the wall (set_openings()) into the
       * outside pressure the closed tube's run goes on in prepare().
       */
      ReflectedTaylorWavePressure(const GasParameters &gas,
                                  double               outside_pressure,
                                  double               tube_length,
                                  double               end_time,
                                  double               cell_size,
                                  const std::optional<Venting> &venting = {});

      /// An opening of the wall: its axial position [m] and area [m^2].
      struct Opening
      {
        /// Axial position from the ignition end [m].
        double position;
        /// Open area [m^2].
        double area;
      };

      /// The openings of the wall from now on (needs venting). The same on
      /// every rank.
      void
      set_openings(const std::vector<Opening> &openings);

      /// The mass of gas that has left through the openings [kg].
      double
      vented_mass() const;

      /// Run the closed tube's solver on to the first row at or after
      /// @p t (with venting; else the table is complete).
      void
      prepare(double t) override;

      /// Write or read the state of the vented run (a checkpoint).
      void
      serialize(Archive &archive);

      double
      pressure(double x, double t) const override;

      void
      pressures(const dealii::ArrayView<const double> &x,
                double                                 t,
                const dealii::ArrayView<double>       &p) const override;

    private:
      TaylorWavePressure incident;
      /// The closed tube's run and the table of its rows so far.
      DetonationRows    closed_run;
      TabulatedPressure closed_tube;
      TabulatedPressure long_tube;
      /// Cross-section of the tube with venting, 0 without [m^2].
      double cross_section;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
