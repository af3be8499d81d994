#ifndef meshfrac_tests_tests_h
#define meshfrac_tests_tests_h

// The project's small test header (Debian ships no deal.II tests/tests.h).
//
// A test writes the quantities it checks, with fixed precision, to the file
// "output" that the test suite compares with NAME.output by numdiff; each
// check() also prints OK or FAILED, and a failed check makes the test exit
// with status 1 so that the RUN stage already fails. Only rank 0 writes;
// checks must be called with the same outcome on every rank (use reduced
// values).

#include <deal.II/base/mpi.h>
#include <fstream>
#include <iomanip>
#include <string>

namespace meshfrac_test
{
  class Log
  {
  public:
    Log()
      : root(!mpi_initialized() ||
             dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      if (root)
        file.open("output");
      file << std::setprecision(8);
    }

    template <typename T>
    Log &
    operator<<(const T &value)
    {
      if (root)
        file << value;
      return *this;
    }

    /// Manipulators such as std::endl and std::scientific.
    Log &
    operator<<(std::ostream &(*manipulator)(std::ostream &))
    {
      if (root)
        file << manipulator;
      return *this;
    }

    /// Record and print the outcome of a check.
    void
    check(const bool ok, const std::string &what)
    {
      *this << "check " << what << ": " << (ok ? "OK" : "FAILED") << '\n';
      failed = failed || !ok;
    }

    /// The exit status of the test: 1 if any check failed.
    int
    status() const
    {
      return failed ? 1 : 0;
    }

  private:
    static bool
    mpi_initialized()
    {
      int initialized = 0;
      MPI_Initialized(&initialized);
      return initialized != 0;
    }

    const bool    root;
    std::ofstream file;
    bool          failed = false;
  };
} // namespace meshfrac_test

#endif
