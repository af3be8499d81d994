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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <fstream>
#include <iomanip>
#include <limits>
#include <string>

namespace meshfrac_test
{
  /**
   * @p value written as "M x10^E", the mantissa M in [1, 10) with
   * @p decimals decimals and the decimal exponent E ("0" for 0). numdiff
   * (its separators include the space and the ^) compares the mantissa
   * with its absolute tolerance 1e-6 and the exponent exactly, so a small
   * number such as a strain 2.9e-4 is compared to its printed digits (up to
   * 6 decimals), whatever its magnitude, where the plain 2.9e-4 would pass
   * numdiff's absolute tolerance whatever its value.
   */
  inline std::string
  pinned_scientific(const double value, const int decimals)
  {
    if (value == 0 || !std::isfinite(value))
      return value == 0 ? "0" : std::to_string(value);
    int    exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    char   buffer[64];
    double mantissa = value / std::pow(10., exponent);
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, mantissa);
    if (std::abs(std::stod(buffer)) >= 10) // rounded up to the next decade
      mantissa /= 10, ++exponent;
    else if (std::abs(std::stod(buffer)) < 1) // log10 rounded down
      mantissa *= 10, --exponent;
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, mantissa);
    return std::string(buffer) + " x10^" + std::to_string(exponent);
  }



  /**
   * The larger of @p a and @p b, or NaN if either is NaN. std::max(a, b)
   * returns a when b is NaN (NaN < x is false), so a running maximum would
   * silently drop a NaN; this one keeps it, and a check "max < bound" then
   * fails.
   */
  inline double
  nan_max(const double a, const double b)
  {
    return std::isnan(a) || std::isnan(b) ?
             std::numeric_limits<double>::quiet_NaN() :
             std::max(a, b);
  }

  /**
   * The maximum of @p value over the ranks of @p comm, NaN if it is NaN on
   * any rank (MPI_MAX need not propagate a NaN). Collective.
   */
  inline double
  nan_max_over_ranks(const double value, const MPI_Comm comm)
  {
    const bool any_nan =
      dealii::Utilities::MPI::max(std::isnan(value) ? 1 : 0, comm) == 1;
    return any_nan ? std::numeric_limits<double>::quiet_NaN() :
                     dealii::Utilities::MPI::max(value, comm);
  }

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
