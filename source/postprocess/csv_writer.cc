#include <cstdio>
#include <meshfrac/postprocess/csv_writer.h>
#include <stdexcept>

namespace meshfrac
{
  namespace Postprocess
  {
    CsvWriter::CsvWriter(const std::string              &filename,
                         const std::vector<std::string> &columns,
                         const MPI_Comm                 &comm)
      : n_columns(columns.size())
    {
      if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      file.open(filename);
      for (unsigned int i = 0; i < columns.size(); ++i)
        file << (i > 0 ? "," : "") << columns[i];
      file << '\n' << std::flush;
      if (!file)
        throw std::runtime_error("cannot write '" + filename + "'");
    }



    void
    CsvWriter::add_row(const std::vector<double> &values)
    {
      if (values.size() != n_columns)
        throw std::logic_error(
          "CsvWriter: a row with the wrong number of values");
      if (!file.is_open())
        return;
      char buffer[32];
      for (unsigned int i = 0; i < values.size(); ++i)
        {
          std::snprintf(buffer, sizeof(buffer), "%.10g", values[i]);
          file << (i > 0 ? "," : "") << buffer;
        }
      file << '\n' << std::flush;
    }
  } // namespace Postprocess
} // namespace meshfrac
