#include <algorithm>
#include <cmath>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/constant_pressure.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/reflected_taylor_wave_pressure.h>
#include <meshfrac/loading/tabulated_pressure.h>
#include <meshfrac/loading/taylor_wave_pressure.h>

namespace meshfrac
{
  namespace Loading
  {
    void
    PressureHistory::prepare(double)
    {
    }



    void
    PressureHistory::pressures(const dealii::ArrayView<const double> &x,
                               const double                           t,
                               const dealii::ArrayView<double>       &p) const
    {
      AssertDimension(x.size(), p.size());
      for (unsigned int i = 0; i < x.size(); ++i)
        p[i] = pressure(x[i], t);
    }



    ConstantPressure::ConstantPressure(const double pressure,
                                       const double ramp_time)
      : value(pressure)
      , ramp_time(ramp_time)
    {
    }



    double
    ConstantPressure::pressure(const double, const double t) const
    {
      if (t < 0)
        return 0;
      return ramp_time > 0 ? value * std::min(t / ramp_time, 1.) : value;
    }



    TaylorWavePressure::TaylorWavePressure(const CJState &cj,
                                           const double   outside_pressure)
      : flow(cj)
      , outside_pressure(outside_pressure)
    {
    }



    double
    TaylorWavePressure::pressure(const double x, const double t) const
    {
      return flow.pressure(x, t) - outside_pressure;
    }



    TabulatedPressure::TabulatedPressure(PressureTable      table_in,
                                         const double       axial_origin,
                                         const double       outside_pressure,
                                         const double       tube_length,
                                         const double       end_time,
                                         const std::string &table_name)
      : table(std::move(table_in))
      , axial_origin(axial_origin)
      , outside_pressure(outside_pressure)
    {
      // Coverage within a relative 1e-9 of the extent (the file's 10 digits).
      const double x_begin = table.stations.front(),
                   x_end   = table.stations.back();
      const double x_slack = 1e-9 * (x_end - x_begin);
      require_input(x_begin <= axial_origin + x_slack &&
                      x_end >= axial_origin + tube_length - x_slack,
                    table_name + ": the stations cover x = " +
                      format_number(x_begin) + " .. " + format_number(x_end) +
                      " m, but the tube needs " + format_number(axial_origin) +
                      " .. " + format_number(axial_origin + tube_length) +
                      " m (Loading/Table axial origin + Geometry/Tube length)");
      const double t_begin = table.times.front(), t_end = table.times.back();
      const double t_slack = 1e-9 * (t_end - t_begin);
      require_input(t_begin <= t_slack && t_end >= end_time - t_slack,
                    table_name + ": the times cover t = " +
                      format_number(t_begin) + " .. " + format_number(t_end) +
                      " s, but the run needs 0 .. " + format_number(end_time) +
                      " s (Solver/End time)");
    }



    void
    TabulatedPressure::append_row(const double               t,
                                  const std::vector<double> &row)
    {
      Assert(t > table.times.back(), dealii::ExcMessage("rows go forward"));
      table.add_row(t, row);
    }



    void
    TabulatedPressure::serialize_rows(Archive &archive)
    {
      archive &table.times &table.pressures;
    }



    std::pair<unsigned int, double>
    TabulatedPressure::locate(const std::vector<double> &grid,
                              const double               value)
    {
      const auto upper = std::upper_bound(grid.begin(), grid.end(), value);
      const unsigned int n =
        std::clamp<long>(upper - grid.begin() - 1,
                         0,
                         static_cast<long>(grid.size()) - 2);
      const double w =
        std::clamp((value - grid[n]) / (grid[n + 1] - grid[n]), 0., 1.);
      return {n, w};
    }



    double
    TabulatedPressure::interpolate(
      const double                           x,
      const std::pair<unsigned int, double> &time) const
    {
      const auto [j, wx] = locate(table.stations, x + axial_origin);
      const auto [n, wt] = time;
      const double before =
        (1 - wx) * table.pressure(n, j) + wx * table.pressure(n, j + 1);
      const double after =
        (1 - wx) * table.pressure(n + 1, j) + wx * table.pressure(n + 1, j + 1);
      return (1 - wt) * before + wt * after - outside_pressure;
    }



    double
    TabulatedPressure::pressure(const double x, const double t) const
    {
      return interpolate(x, locate(table.times, t));
    }



    void
    TabulatedPressure::pressures(const dealii::ArrayView<const double> &x,
                                 const double                           t,
                                 const dealii::ArrayView<double>       &p) const
    {
      AssertDimension(x.size(), p.size());
      const auto time = locate(table.times, t);
      for (unsigned int i = 0; i < x.size(); ++i)
        p[i] = interpolate(x[i], time);
    }



    std::unique_ptr<PressureHistory>
    create_pressure_history(const LoadingParameters &parameters,
                            const double             tube_length,
                            const double             end_time)
    {
      using Model = LoadingParameters::Model;
      if (parameters.model == Model::constant_pressure)
        return std::make_unique<ConstantPressure>(parameters.pressure,
                                                  parameters.ramp_time);
      if (parameters.model == Model::taylor_wave &&
          parameters.far_end == LoadingParameters::FarEnd::closed)
        return std::make_unique<ReflectedTaylorWavePressure>(
          parameters.gas,
          parameters.outside_pressure,
          tube_length,
          end_time,
          reflection_cell_size);
      if (parameters.model == Model::taylor_wave)
        return std::make_unique<TaylorWavePressure>(
          TwoGammaGas(parameters.gas).chapman_jouguet(),
          parameters.outside_pressure);

      const std::string name = "Loading/Table file = " + parameters.table_file;
      PressureTable     table;
      try
        {
          table = PressureTable::read(parameters.table_file);
        }
      catch (const InputError &e)
        {
          throw InputError("Loading/Table file = " + std::string(e.what()));
        }

      // The table must have been computed for the gas of Loading/Gas.
      const auto expected = parameters.gas.named_values();
      const auto entries  = GasParameters::entry_names();
      for (const auto &[key, value] : table.gas)
        for (unsigned int i = 0; i < expected.size(); ++i)
          if (expected[i].first == key &&
              std::abs(value - expected[i].second) > 1e-9 * std::abs(value))
            throw InputError(
              describe_entry("Loading/Gas/" + entries[i], expected[i].second) +
              " differs from the gas of the table " + parameters.table_file +
              " (" + key + " " + format_number(value) + ")");

      return std::make_unique<TabulatedPressure>(std::move(table),
                                                 parameters.table_axial_origin,
                                                 parameters.outside_pressure,
                                                 tube_length,
                                                 end_time,
                                                 name);
    }
  } // namespace Loading
} // namespace meshfrac
