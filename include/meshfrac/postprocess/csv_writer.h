#ifndef meshfrac_postprocess_csv_writer_h
#define meshfrac_postprocess_csv_writer_h

#include <deal.II/base/mpi.h>
#include <fstream>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * A CSV time series (statistics.csv, gauges.csv): a header of column
     * names, then one row of numbers per call, 10 significant digits,
     * flushed at once so that a running job can be watched. Only rank 0 of
     * the communicator writes; add_row() must get the same values on all
     * ranks (reduced quantities).
     */
    class CsvWriter
    {
    public:
      /// Create @p filename on rank 0 of @p comm and write the header of
      /// @p columns (throws std::runtime_error if it cannot be written).
      CsvWriter(const std::string              &filename,
                const std::vector<std::string> &columns,
                const MPI_Comm                 &comm);

      /// Append a row; the number of values must match the columns.
      void
      add_row(const std::vector<double> &values);

    private:
      const unsigned int n_columns;
      std::ofstream      file;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
