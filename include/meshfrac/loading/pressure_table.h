#ifndef meshfrac_loading_pressure_table_h
#define meshfrac_loading_pressure_table_h

#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * A wall-pressure history p(x, t) on a grid of stations and times, as
     * meshfrac-detonation writes it and Loading/Model = pressure table reads
     * it.
     *
     * File format (text, version 1; doc/detonation.md):
     *
     *     # comment lines begin with '#', anywhere
     *     meshfrac-pressure-history 1
     *     gas initial_pressure 100000          (optional, one line per
     *     gas initial_temperature 295           GasParameters value, SI)
     *     ...
     *     stations N x_1 x_2 ... x_N           (axial positions [m] from the
     *                                           ignition end, increasing)
     *     times M
     *     t_1 p(x_1, t_1) ... p(x_N, t_1)      (M rows: time [s] and N
     *     ...                                   absolute pressures [Pa],
     *     t_M p(x_1, t_M) ... p(x_N, t_M)       times increasing)
     *
     * Numbers are written with 10 significant digits (the pressures are
     * known to far less than that; round trip error < 1e-9 relative).
     */
    struct PressureTable
    {
      /// The gas description of the run: (name, value) pairs, may be empty.
      std::vector<std::pair<std::string, double>> gas;
      /// Station positions [m], strictly increasing.
      std::vector<double> stations;
      /// Times [s], strictly increasing.
      std::vector<double> times;
      /// p(x_j, t_n) at index n * stations.size() + j [Pa].
      std::vector<double> pressures;

      /// p(x_j, t_n).
      double
      pressure(unsigned int time_index, unsigned int station_index) const;

      /// Append the row of pressures at time @p t (one value per station).
      void
      add_row(double t, const std::vector<double> &row);

      /**
       * Write the table to @p filename: to a temporary file first, renamed
       * when complete. Throws InputError if the file cannot be written.
       */
      void
      write(const std::string &filename) const;

      /**
       * Read a table. Every problem (missing file, wrong header, a number
       * that does not parse, a row with the wrong number of values,
       * stations or times not increasing, fewer than 2 stations or times)
       * throws an InputError "FILE: line L: ...".
       */
      static PressureTable
      read(const std::string &filename);
    };
  } // namespace Loading
} // namespace meshfrac

#endif
