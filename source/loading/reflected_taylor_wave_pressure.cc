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
       * The parameters of the reactive Euler run in a closed tube of
       * @p n_cells cells of length @p length, to @p end_time, with the
       * stations and rows of meshfrac-detonation's defaults.
       */
      DetonationParameters
      run_parameters(const GasParameters &gas,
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
        return parameters;
      }



      /// The wall-pressure table of the run @p parameters.
      TabulatedPressure
      solver_table(const DetonationParameters &parameters)
      {
        std::ostringstream progress;
        return TabulatedPressure(
          simulate_detonation(parameters, progress).table,
          0,
          0,
          parameters.euler.length,
          parameters.end_time,
          "Loading/Far end = closed");
      }



      /// The table of the first two rows of @p run (which it advances).
      TabulatedPressure
      first_rows(DetonationRows &run)
      {
        PressureTable table;
        table.stations = run.stations();
        table.add_row(run.solver().time(), run.wall_pressures());
        run.advance_to_next_row();
        table.add_row(run.solver().time(), run.wall_pressures());
        const double covered = run.solver().time();
        return TabulatedPressure(std::move(table),
                                 0,
                                 0,
                                 run.stations().back(),
                                 covered,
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



      /// The closed tube's run with @p venting (if any) into
      /// @p outside_pressure.
      DetonationParameters
      closed_parameters(
        const GasParameters &gas,
        const double         outside_pressure,
        const double         tube_length,
        const double         end_time,
        const double         cell_size,
        const std::optional<ReflectedTaylorWavePressure::Venting> &venting)
      {
        require_input(tube_length / cell_size >= 10,
                      "Loading/Far end = closed needs a tube of at least 10 "
                      "cells of the detonation solver");
        DetonationParameters parameters = run_parameters(
          gas, tube_length, cells(tube_length, cell_size), end_time);
        if (venting)
          {
            parameters.euler.cross_section = venting->cross_section;
            parameters.euler.discharge_coefficient =
              venting->discharge_coefficient;
            parameters.euler.outside_pressure = outside_pressure;
          }
        return parameters;
      }
    } // namespace



    ReflectedTaylorWavePressure::ReflectedTaylorWavePressure(
      const GasParameters          &gas,
      const double                  outside_pressure,
      const double                  tube_length,
      const double                  end_time,
      const double                  cell_size,
      const std::optional<Venting> &venting)
      : incident(TwoGammaGas(gas).chapman_jouguet(), outside_pressure)
      , closed_run(closed_parameters(gas,
                                     outside_pressure,
                                     tube_length,
                                     end_time,
                                     cell_size,
                                     venting))
      , closed_tube(first_rows(closed_run))
      , long_tube([&]() {
        const unsigned int k =
          doublings(tube_length, closed_run.cj().detonation_speed, end_time);
        // Doubling the length and the (integer) number of cells keeps the
        // cell size to the last bit, whatever the length.
        return solver_table(run_parameters(gas,
                                           std::ldexp(tube_length, k),
                                           cells(tube_length, cell_size) << k,
                                           end_time));
      }())
      , cross_section(venting ? venting->cross_section : 0)
    {
      // Without venting, nothing changes the closed tube's run: all of it
      // now.
      if (!venting)
        ReflectedTaylorWavePressure::prepare(end_time);
    }



    void
    ReflectedTaylorWavePressure::set_openings(
      const std::vector<Opening> &openings)
    {
      AssertThrow(cross_section > 0,
                  dealii::ExcMessage("openings need a load with venting"));
      ReactiveEulerSolver &solver = closed_run.solver();
      std::vector<double>  area_per_length(solver.n_cells(), 0.);
      const double         dx = solver.cell_size();
      for (const Opening &o : openings)
        {
          const unsigned int i =
            std::min<long>(std::max(0l,
                                    std::lround(std::floor(o.position / dx))),
                           solver.n_cells() - 1);
          area_per_length[i] += o.area / dx;
        }
      solver.set_vent_areas(area_per_length);
    }



    double
    ReflectedTaylorWavePressure::vented_mass() const
    {
      return closed_run.solver().vented_mass() * cross_section;
    }



    void
    ReflectedTaylorWavePressure::prepare(const double t)
    {
      while (closed_tube.last_time() < t &&
             closed_run.row() < closed_run.n_rows())
        {
          closed_run.advance_to_next_row();
          closed_tube.append_row(closed_run.solver().time(),
                                 closed_run.wall_pressures());
        }
    }



    void
    ReflectedTaylorWavePressure::serialize(Archive &archive)
    {
      archive.section("ReflectedTaylorWavePressure");
      closed_run.serialize(archive);
      closed_tube.serialize_rows(archive);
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
