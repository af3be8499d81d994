#ifndef meshfrac_loading_tabulated_pressure_h
#define meshfrac_loading_tabulated_pressure_h

#include <meshfrac/core/archive.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/pressure_table.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * The wall pressure of a PressureTable, bilinear in the table's station
     * position and time, minus the pressure outside the tube. The tube point
     * x reads the table at x + axial origin. Queries outside the table (which
     * the constructor rules out for the tube and the run) take the value at
     * the nearest edge.
     */
    class TabulatedPressure : public PressureHistory
    {
    public:
      /**
       * @p table_name names the table in error messages. Throws InputError
       * unless the stations cover [origin, origin + @p tube_length] and the
       * times cover [0, @p end_time].
       */
      TabulatedPressure(PressureTable      table,
                        double             axial_origin,
                        double             outside_pressure,
                        double             tube_length,
                        double             end_time,
                        const std::string &table_name);

      double
      pressure(double x, double t) const override;

      void
      pressures(const dealii::ArrayView<const double> &x,
                double                                 t,
                const dealii::ArrayView<double>       &p) const override;

      /// Extend the table by the row @p row of pressures at the stations at
      /// the time @p t, later than the last row's.
      void
      append_row(double t, const std::vector<double> &row);

      /// The time of the last row [s].
      double
      last_time() const
      {
        return table.times.back();
      }

      /// Write or read the rows (a checkpoint of an extended table).
      void
      serialize_rows(Archive &archive);

    private:
      /// Index n and weight w with value = (1 - w) v[n] + w v[n + 1].
      static std::pair<unsigned int, double>
      locate(const std::vector<double> &grid, double value);

      /// The pressure at @p x in the time interval (n, n + 1) with weight w.
      double
      interpolate(double x, const std::pair<unsigned int, double> &time) const;

      PressureTable table;
      double        axial_origin;
      double        outside_pressure;
    };
  } // namespace Loading
} // namespace meshfrac

#endif
