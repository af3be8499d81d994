#include <algorithm>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/time_integration/checkpoint.h>
#include <sstream>
#include <vector>

namespace meshfrac
{
  namespace TimeIntegration
  {
    namespace fs = std::filesystem;

    namespace
    {
      /// The layout of the state files; a checkpoint of another one is
      /// refused.
      constexpr unsigned int format = 3;

      /// The FNV-1a hash of the file @p name (0 if it cannot be read).
      std::uint64_t
      file_hash(const fs::path &name)
      {
        std::ifstream in(name, std::ios::binary);
        if (!in)
          return 0;
        std::uint64_t h = 0xcbf29ce484222325ULL;
        for (char c; in.get(c);)
          h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
        return h;
      }

      /// The checkpoint directories of @p directory with a header, oldest
      /// first.
      std::vector<fs::path>
      complete_checkpoints(const fs::path &directory)
      {
        std::vector<fs::path> found;
        std::error_code       error;
        for (const auto &entry : fs::directory_iterator(directory, error))
          {
            const std::string name = entry.path().filename().string();
            if (name.rfind("checkpoint-", 0) == 0 &&
                fs::exists(entry.path() / "header"))
              found.push_back(entry.path());
          }
        // The names hold the zero-padded step.
        std::sort(found.begin(), found.end());
        return found;
      }

      /// The header's entry @p key (one line "key value").
      std::string
      header_entry(const std::string &header, const std::string &key)
      {
        std::istringstream lines(header);
        for (std::string line; std::getline(lines, line);)
          if (line.rfind(key + " ", 0) == 0)
            return line.substr(key.size() + 1);
        return "";
      }

      /// The header of checkpoint @p path, read on rank 0 and broadcast.
      std::string
      read_header(const std::string &path, const MPI_Comm comm)
      {
        std::string header;
        run_on_root(comm, [&]() {
          std::ifstream     in(fs::path(path) / "header");
          std::stringstream text;
          text << in.rdbuf();
          header = text.str();
        });
        return dealii::Utilities::MPI::broadcast(comm, header, 0);
      }
    } // namespace



    Checkpoints::Checkpoints(const std::string &directory, const MPI_Comm comm)
      : directory(directory)
      , comm(comm)
    {
    }



    std::string
    Checkpoints::write(
      const double                                    time,
      const unsigned int                              step,
      const std::function<void(Archive &)>           &serialize,
      const std::function<void(const std::string &)> &add_files) const
    {
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
      const fs::path     temporary = fs::path(directory) / "checkpoint.tmp";
      std::ostringstream name;
      name << "checkpoint-" << std::setw(9) << std::setfill('0') << step;
      const fs::path final_path = fs::path(directory) / name.str();
      run_on_root(comm, [&]() {
        fs::remove_all(temporary);
        fs::create_directories(temporary);
      });
      bool written;
      {
        std::ofstream out(temporary / ("rank-" + std::to_string(rank) + ".bin"),
                          std::ios::binary);
        Archive       archive(out);
        serialize(archive);
        written = static_cast<bool>(out);
      }
      if (dealii::Utilities::MPI::min(int(written), comm) == 0)
        throw std::runtime_error("cannot write the checkpoint in '" +
                                 temporary.string() + "'");
      if (add_files)
        add_files(temporary.string());
      MPI_Barrier(comm);
      run_on_root(comm, [&]() {
        {
          std::ofstream header(temporary / "header");
          header << "meshfrac checkpoint\n"
                 << "format " << format << '\n'
                 << "ranks " << dealii::Utilities::MPI::n_mpi_processes(comm)
                 << '\n'
                 << "time " << std::setprecision(17) << time << '\n'
                 << "step " << step << '\n'
                 << "parameters "
                 << file_hash(fs::path(directory) / "parameters.prm") << '\n';
          if (!header)
            throw std::runtime_error("cannot write the checkpoint header in '" +
                                     temporary.string() + "'");
        }
        fs::remove_all(final_path);
        fs::rename(temporary, final_path);
        std::vector<fs::path> all = complete_checkpoints(directory);
        for (unsigned int k = 0; k + 2 < all.size(); ++k)
          fs::remove_all(all[k]);
      });
      return final_path.string();
    }



    std::string
    Checkpoints::newest() const
    {
      std::string path;
      run_on_root(comm, [&]() {
        const std::vector<fs::path> all = complete_checkpoints(directory);
        if (!all.empty())
          path = all.back().string();
      });
      path = dealii::Utilities::MPI::broadcast(comm, path, 0);
      const std::string where = "--resume " + directory;
      require_input(!path.empty(),
                    where + ": the directory holds no complete checkpoint "
                            "(checkpoint-*/header); set Output/Checkpoint "
                            "interval or Checkpoint wall time in the run");
      const std::string header = read_header(path, comm);
      require_input(header_entry(header, "format") == std::to_string(format),
                    where + ": " + path +
                      " was written by another version of meshfrac "
                      "(checkpoint format " +
                      header_entry(header, "format") + ", this one reads " +
                      std::to_string(format) + ")");
      const std::string ranks = header_entry(header, "ranks");
      require_input(ranks == std::to_string(
                               dealii::Utilities::MPI::n_mpi_processes(comm)),
                    where + ": " + path + " was written by " + ranks +
                      " MPI ranks; resume it with mpirun -np " + ranks);
      std::uint64_t hash = 0;
      run_on_root(comm, [&]() {
        hash = file_hash(fs::path(directory) / "parameters.prm");
      });
      hash = dealii::Utilities::MPI::broadcast(comm, hash, 0);
      require_input(header_entry(header, "parameters") == std::to_string(hash),
                    where + ": " + path +
                      " was written with another parameters.prm than the "
                      "one in the directory now");
      return path;
    }



    double
    Checkpoints::time_of(const std::string &path) const
    {
      return std::stod(header_entry(read_header(path, comm), "time"));
    }



    void
    Checkpoints::read(const std::string                    &path,
                      const std::function<void(Archive &)> &serialize) const
    {
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
      const fs::path     file =
        fs::path(path) / ("rank-" + std::to_string(rank) + ".bin");
      std::ifstream in(file, std::ios::binary);
      require_input(static_cast<bool>(in),
                    "--resume: cannot read '" + file.string() + "'");
      Archive archive(in);
      serialize(archive);
      require_input(in.peek() == std::char_traits<char>::eof(),
                    "--resume: '" + file.string() +
                      "' holds more than this run reads (another version)");
    }
  } // namespace TimeIntegration
} // namespace meshfrac
