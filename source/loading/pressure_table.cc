#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/pressure_table.h>
#include <sstream>

namespace meshfrac
{
  namespace Loading
  {
    namespace
    {
      const std::string format_name = "meshfrac-pressure-history";

      /// Reads the non-comment lines of a table file and reports errors
      /// with the file name and line number.
      class LineReader
      {
      public:
        explicit LineReader(const std::string &filename)
          : filename(filename)
          , in(filename)
        {
          require_input(static_cast<bool>(in),
                        filename + ": cannot open the pressure table");
        }

        /// The next non-comment, non-blank line; false at the end.
        bool
        next(std::istringstream &line)
        {
          std::string text;
          while (std::getline(in, text))
            {
              ++number;
              const auto start = text.find_first_not_of(" \t\r");
              if (start == std::string::npos || text[start] == '#')
                continue;
              line.clear();
              line.str(text);
              return true;
            }
          return false;
        }

        /// Throw an InputError about the current line.
        [[noreturn]] void
        fail(const std::string &what) const
        {
          throw InputError(filename + ": line " + std::to_string(number) +
                           ": " + what);
        }

        /// The next line, which must exist (@p what is expected there).
        void
        require_next(std::istringstream &line, const std::string &what)
        {
          if (!next(line))
            throw InputError(filename + ": ends before " + what);
        }

        /// Read @p count numbers from @p line, which must hold no more.
        std::vector<double>
        numbers(std::istringstream &line,
                const std::size_t   count,
                const std::string  &what)
        {
          std::vector<double> values(count);
          for (std::size_t i = 0; i < count; ++i)
            if (!(line >> values[i]) || !std::isfinite(values[i]))
              fail("expected " + std::to_string(count) + " numbers (" + what +
                   "), found " + std::to_string(i) + " valid ones");
          std::string rest;
          if (line >> rest)
            fail("more than " + std::to_string(count) + " values (" + what +
                 ")");
          return values;
        }

        /// Fail unless @p values increase strictly.
        void
        require_increasing(const std::vector<double> &values,
                           const std::string         &what)
        {
          for (std::size_t i = 1; i < values.size(); ++i)
            if (!(values[i] > values[i - 1]))
              fail(what + " must increase strictly (value " +
                   std::to_string(i + 1) + " is not larger than value " +
                   std::to_string(i) + ")");
        }

      private:
        std::string   filename;
        std::ifstream in;
        unsigned int  number = 0;
      };



      /// A count after @p keyword at the start of @p line.
      std::size_t
      read_count(LineReader         &reader,
                 std::istringstream &line,
                 const std::string  &keyword)
      {
        std::string word;
        long        count = 0;
        if (!(line >> word) || word != keyword || !(line >> count) || count < 2)
          reader.fail("expected '" + keyword + " N' with N >= 2");
        return static_cast<std::size_t>(count);
      }
    } // namespace



    double
    PressureTable::pressure(const unsigned int time_index,
                            const unsigned int station_index) const
    {
      return pressures[time_index * stations.size() + station_index];
    }



    void
    PressureTable::add_row(const double t, const std::vector<double> &row)
    {
      times.push_back(t);
      pressures.insert(pressures.end(), row.begin(), row.end());
    }



    void
    PressureTable::write(const std::string &filename) const
    {
      const std::string temporary = filename + ".tmp";
      {
        std::ofstream out(temporary);
        out << std::setprecision(10);
        out << "# meshfrac wall-pressure history p(x, t) (format: "
               "include/meshfrac/loading/pressure_table.h, doc/detonation.md)\n"
            << "# x: axial position from the ignition end [m]; t: time since "
               "ignition [s]; p: absolute pressure [Pa]\n"
            << format_name << " 1\n";
        for (const auto &[name, value] : gas)
          out << "gas " << name << ' ' << value << '\n';
        out << "stations " << stations.size();
        for (const double x : stations)
          out << ' ' << x;
        out << "\ntimes " << times.size() << '\n';
        for (std::size_t n = 0; n < times.size(); ++n)
          {
            out << times[n];
            for (std::size_t j = 0; j < stations.size(); ++j)
              out << ' ' << pressure(n, j);
            out << '\n';
          }
        out.close();
        require_input(static_cast<bool>(out),
                      filename + ": cannot write the pressure table");
      }
      std::filesystem::rename(temporary, filename);
    }



    PressureTable
    PressureTable::read(const std::string &filename)
    {
      LineReader         reader(filename);
      std::istringstream line;
      PressureTable      table;

      reader.require_next(line, "the header '" + format_name + " 1'");
      std::string name;
      int         version = 0;
      if (!(line >> name >> version) || name != format_name || version != 1)
        reader.fail("expected the header '" + format_name + " 1'");

      reader.require_next(line, "the line 'stations N x_1 ... x_N'");
      std::string keyword;
      while (line >> keyword && keyword == "gas")
        {
          std::string key;
          double      value;
          if (!(line >> key >> value))
            reader.fail("expected 'gas NAME VALUE'");
          table.gas.emplace_back(key, value);
          reader.require_next(line, "the line 'stations N x_1 ... x_N'");
        }
      line.clear();
      line.seekg(0);
      const std::size_t n_stations = read_count(reader, line, "stations");
      table.stations = reader.numbers(line, n_stations, "station positions");
      reader.require_increasing(table.stations, "the station positions");

      reader.require_next(line, "the line 'times M'");
      const std::size_t n_times = read_count(reader, line, "times");
      if (std::string rest; line >> rest)
        reader.fail("unexpected '" + rest + "' after 'times M'");
      table.pressures.reserve(n_times * n_stations);
      for (std::size_t n = 0; n < n_times; ++n)
        {
          reader.require_next(line,
                              "time row " + std::to_string(n + 1) + " of " +
                                std::to_string(n_times));
          const std::vector<double> row =
            reader.numbers(line,
                           n_stations + 1,
                           "a time and one pressure per station");
          if (n > 0 && !(row[0] > table.times.back()))
            reader.fail("the times must increase strictly");
          for (std::size_t j = 1; j < row.size(); ++j)
            if (row[j] < 0)
              reader.fail("the pressures are absolute and must not be "
                          "negative (station " +
                          std::to_string(j) + ": " + format_number(row[j]) +
                          " Pa)");
          table.add_row(row[0],
                        std::vector<double>(row.begin() + 1, row.end()));
        }
      if (reader.next(line))
        reader.fail("data after the last of the " + std::to_string(n_times) +
                    " time rows");
      return table;
    }
  } // namespace Loading
} // namespace meshfrac
