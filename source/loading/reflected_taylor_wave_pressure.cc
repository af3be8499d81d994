#include <cmath>
#include <meshfrac/core/input_error.h>
#include <meshfrac/loading/detonation_run.h>
#include <meshfrac/loading/reflected_taylor_wave_pressure.h>
#include <meshfrac/loading/two_gamma_gas.h>
#include <sstream>

namespace meshfrac
{
  namespace Loading
  {
    namespace
    {
      /**
       * The wall-pressure table of the reactive Euler solver in a closed
       * tube of @p n_cells cells of length @p length, to @p end_time, with
       * the stations and rows of meshfrac-detonation's defaults.
       */
      TabulatedPressure
      solver_table(const GasParameters &gas,
                   const double         length,
                   const unsigned int   n_cells,
                   const double         end_time)
      {
        DetonationParameters parameters;
        parameters.gas               = gas;
        parameters.euler.length      = length;
        parameters.euler.n_cells     = n_cells;
        parameters.end_time          = end_time;
        parameters.plot              = false;
        parameters.progress_interval = 0;
        std::ostringstream progress;
        return TabulatedPressure(
          simulate_detonation(parameters, progress).table,
          0,
          0,
          length,
          end_time,
          "Loading/Far end = closed");
      }



      /// The solver's cells in the closed tube of length @p length.
      unsigned int
      cells(const double length, const double cell_size)
      {
        return static_cast<unsigned int>(std::lround(length / cell_size));
      }



      /// The number of doublings of @p length past which the front of
      /// speed @p speed does not get by @p end_time.
      unsigned int
      doublings(const double length, const double speed, const double end_time)
      {
        unsigned int k = 1;
        // A margin of 10 cells' worth of front smearing on 0.5 mm cells.
        while (std::ldexp(length, k) < speed * end_time + 0.005)
          ++k;
        return k;
      }
    } // namespace



    ReflectedTaylorWavePressure::ReflectedTaylorWavePressure(
      const GasParameters &gas,
      const double         outside_pressure,
      const double         tube_length,
      const double         end_time,
      const double         cell_size)
      : incident(TwoGammaGas(gas).chapman_jouguet(), outside_pressure)
      , closed_tube(solver_table(gas,
                                 tube_length,
                                 cells(tube_length, cell_size),
                                 end_time))
      , long_tube([&]() {
        const unsigned int k =
          doublings(tube_length,
                    TwoGammaGas(gas).chapman_jouguet().detonation_speed,
                    end_time);
        // Doubling the length and the (integer) number of cells keeps the
        // cell size to the last bit, whatever the length.
        return solver_table(gas,
                            std::ldexp(tube_length, k),
                            cells(tube_length, cell_size) << k,
                            end_time);
      }())
    {
      require_input(tube_length / cell_size >= 10,
                    "Loading/Far end = closed needs a tube of at least 10 "
                    "cells of the detonation solver");
    }



    double
    ReflectedTaylorWavePressure::pressure(const double x, const double t) const
    {
      // The difference first: it is 0 exactly where the runs agree.
      return incident.pressure(x, t) +
             (closed_tube.pressure(x, t) - long_tube.pressure(x, t));
    }



    void
    ReflectedTaylorWavePressure::pressures(
      const dealii::ArrayView<const double> &x,
      const double                           t,
      const dealii::ArrayView<double>       &p) const
    {
      AssertDimension(x.size(), p.size());
      std::vector<double> closed(x.size()), open(x.size());
      incident.pressures(x, t, p);
      closed_tube.pressures(x, t, dealii::make_array_view(closed));
      long_tube.pressures(x, t, dealii::make_array_view(open));
      for (unsigned int i = 0; i < x.size(); ++i)
        p[i] += (closed[i] - open[i]);
    }
  } // namespace Loading
} // namespace meshfrac
