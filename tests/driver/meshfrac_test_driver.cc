// The TEST_TARGET of the .prm tests: runs meshfrac on the parameter file
// in-process (so that it works under mpirun) and writes to "output" what a
// test compares: the exit status, the error line (with the directory of the
// parameter file removed), the entries of summary.json that do not depend
// on the machine (no timings, no rank count) and the result of the checks
// the parameter file asks for.
//
// Numbers of the summary. Each number is written as a mantissa in [1, 10)
// with 7 decimals and a separate decimal exponent, "2.8673000 x10^-4"
// (integers as they are): numdiff splits the fields at the space and the ^
// and compares the mantissa with its absolute tolerance 1e-6, i.e. every
// number to 1e-7 .. 1e-6 relative whatever its magnitude, and the exponent
// exactly (a small SI number such as a strain 2.9e-4 or a time 3e-6 would
// otherwise pass numdiff's absolute tolerance whatever its value). Round-off
// noise is not pinned: a number whose magnitude is at most the floor of its
// key is written as 0, so that a physically zero quantity that comes out as
// 1e-17 on one rank and 3e-18 on two compares equal. The floors (absolute,
// SI units, by the top-level key of the summary line):
//   relative_residual                      1e-10 (a direct solve's round-off
//                                          is ~1e-14; an inaccurate solve
//                                          exceeds 1e-10, and a check in the
//                                          parameter file can bound it)
//   energy_error                           1e-12 (relative)
//   *_energy, *_work                       1e-12 J (the tests' energies are
//                                          >= 1e-3 J)
//   *plastic_strain                        1e-12
//   *stress*                               1e-3 Pa (the stresses are >= 1 MPa)
//   any other key                          1e-15 (SI; the smallest physical
//                                          summary numbers are ~1e-7: times
//                                          in s, volumes in m^3)
// A value that sits on a decade boundary (9.99999999e-5 against 1e-4) would
// change its exponent through round-off; no summary value of the tests does.
//
// Checks. A comment line of the parameter file (deal.II's ParameterHandler
// ignores it, so meshfrac does)
//   # check: KEY OP VALUE [TOLERANCE]
// is evaluated after the run against the full-precision values:
//   KEY        a key of summary.json, nested keys joined by '.'
//              (gauge_hoop_strains.back, boundary_areas.notch); "status"
//              (the exit status of the run) or "error" (the error line,
//              only with OP contains)
//   OP         =   |x - VALUE| <= TOLERANCE
//              !=  x != VALUE
//              <, <=, >, >=  x OP VALUE
//              contains  the rest of the line is a text the error line (or
//                        the string value of KEY) must contain
//   VALUE      a number, a key, or NUMBER*KEY (e.g. 1e-6*external_work)
//   TOLERANCE  with = only (required): absolute ("1e-12") or, with a
//              trailing %, relative to |VALUE| ("0.5%")
// The driver writes one line per check, "check KEY OP VALUE [TOLERANCE]:
// passed" or ": FAILED (value ...)", into "output" and exits with status 1
// when a check failed, so that the test fails in deal.II's run step even if
// someone regenerated the expected output. A key missing from the summary
// (e.g. after a failed run) fails its check.

#include "tests.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cmath>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <meshfrac/application/program.h>
#include <meshfrac/application/simulation.h>
#include <optional>
#include <regex>
#include <sstream>

namespace
{
  std::string
  replace_all(std::string text, const std::string &from, const std::string &to)
  {
    for (std::size_t at = text.find(from);
         !from.empty() && at != std::string::npos;
         at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }

  /// The floor (see the top of the file) below which a number of the
  /// summary line with top-level key @p key is written as 0.
  double
  noise_floor(const std::string &key)
  {
    static const std::vector<std::pair<std::regex, double>> floors = {
      {std::regex("relative_residual"), 1e-10},
      {std::regex("energy_error|_energy$|_work$|plastic_strain$"), 1e-12},
      {std::regex("stress"), 1e-3}};
    for (const auto &[pattern, floor] : floors)
      if (std::regex_search(key, pattern))
        return floor;
    return 1e-15;
  }

  /**
   * The JSON number @p token written as the top of the file says: an
   * integer as it is, 0 when its magnitude is at most @p floor, otherwise
   * "M.MMMMMMM x10^E" with the mantissa M in [1, 10).
   */
  std::string
  pinned_number(const std::string &token, const double floor)
  {
    const double value = std::stod(token);
    if (std::abs(value) <= floor)
      return "0";
    if (token.find_first_of(".eE") == std::string::npos)
      return token;
    return meshfrac_test::pinned_scientific(value, 7);
  }

  /// The line @p line of summary.json with its numbers (outside the quoted
  /// strings) written by pinned_number() with the floor of its key.
  std::string
  pinned_summary_line(const std::string &line)
  {
    static const std::regex key_pattern(R"|(^\s*"([^"]*)")|");
    static const std::regex number(R"([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
    std::smatch             key;
    const double            floor = std::regex_search(line, key, key_pattern) ?
                                      noise_floor(key[1].str()) :
                                      noise_floor("");
    std::string             result;
    std::size_t             at = 0;
    while (at < line.size())
      {
        if (line[at] == '"')
          {
            const std::size_t end = line.find('"', at + 1);
            const std::size_t stop =
              (end == std::string::npos ? line.size() : end + 1);
            result += line.substr(at, stop - at);
            at = stop;
            continue;
          }
        std::smatch match;
        const auto  rest = line.cbegin() + at;
        if (std::regex_search(rest,
                              line.cend(),
                              match,
                              number,
                              std::regex_constants::match_continuous))
          {
            result += pinned_number(match.str(), floor);
            at += match.length();
          }
        else
          result += line[at++];
      }
    return result;
  }

  /// The text after "# check: " of every check line of @p prm_file.
  std::vector<std::string>
  check_lines(const std::string &prm_file)
  {
    static const std::string marker = "# check:";
    std::vector<std::string> checks;
    std::ifstream            in(prm_file);
    for (std::string line; std::getline(in, line);)
      if (line.compare(0, marker.size(), marker) == 0)
        checks.push_back(std::regex_replace(line.substr(marker.size()),
                                            std::regex(R"(^\s+|\s+$)"),
                                            ""));
    return checks;
  }

  /// What the checks read: the exit status, the error line and the summary.
  struct RunResult
  {
    int                         status;
    std::string                 error;
    boost::property_tree::ptree summary;
  };

  /// The string value of @p key, if the run has it.
  std::optional<std::string>
  text_of(const RunResult &run, const std::string &key)
  {
    if (key == "status")
      return std::to_string(run.status);
    if (key == "error")
      return run.error;
    if (const auto value = run.summary.get_optional<std::string>(key))
      return *value;
    return std::nullopt;
  }

  /// The number that @p term (a number, a key or NUMBER*KEY) stands for.
  std::optional<double>
  number_of(const RunResult &run, const std::string &term)
  {
    const std::size_t times = term.find('*');
    if (times != std::string::npos)
      {
        const auto factor = number_of(run, term.substr(0, times));
        const auto value  = number_of(run, term.substr(times + 1));
        if (factor && value)
          return *factor * *value;
        return std::nullopt;
      }
    std::string text = term;
    if (const auto value = text_of(run, term))
      text = *value;
    try
      {
        std::size_t  used = 0;
        const double x    = std::stod(text, &used);
        if (used == text.size())
          return x;
      }
    catch (const std::exception &)
      {
      }
    return std::nullopt;
  }

  /**
   * Evaluate the check @p check (the syntax at the top of the file) on
   * @p run; return "passed" or "FAILED (...)".
   */
  std::string
  evaluate(const RunResult &run, const std::string &check)
  {
    std::istringstream words(check);
    std::string        key, op;
    words >> key >> op;
    if (op == "contains")
      {
        std::string text;
        std::getline(words >> std::ws, text);
        const auto value = text_of(run, key);
        if (!value)
          return "FAILED (no " + key + ")";
        return value->find(text) != std::string::npos ?
                 "passed" :
                 "FAILED (value '" + *value + "')";
      }
    std::string reference, tolerance, extra;
    words >> reference >> tolerance >> extra;
    const auto x     = number_of(run, key);
    const auto bound = number_of(run, reference);
    if (!x)
      return "FAILED (no number " + key + ")";
    if (!bound)
      return "FAILED (no number " + reference + ")";
    bool passed;
    if (op == "=")
      {
        const bool relative = !tolerance.empty() && tolerance.back() == '%';
        const auto allowed =
          number_of(run,
                    relative ? tolerance.substr(0, tolerance.size() - 1) :
                               tolerance);
        if (!allowed || !extra.empty())
          return "FAILED (= needs one TOLERANCE, absolute or N%)";
        passed = std::abs(*x - *bound) <=
                 (relative ? 0.01 * *allowed * std::abs(*bound) : *allowed);
      }
    else if (!tolerance.empty())
      return "FAILED (a TOLERANCE is for = only)";
    else if (op == "!=")
      passed = (*x != *bound);
    else if (op == "<")
      passed = (*x < *bound);
    else if (op == "<=")
      passed = (*x <= *bound);
    else if (op == ">")
      passed = (*x > *bound);
    else if (op == ">=")
      passed = (*x >= *bound);
    else
      return "FAILED (unknown operator '" + op + "')";
    if (passed)
      return "passed";
    std::ostringstream failure;
    failure << std::setprecision(10) << "FAILED (value " << *x << ", against "
            << *bound << ')';
    return failure.str();
  }

  std::string
  output_directory_of(const std::string &prm_file)
  {
    dealii::ParameterHandler prm;
    meshfrac::Simulation::declare_parameters(prm);
    prm.parse_input(prm_file, "", true);
    return prm.get("Output directory");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 2)
    {
      std::cerr << "usage: meshfrac-test-driver FILE.prm\n";
      return 1;
    }
  const std::string prm_file = argv[1];
  RunResult         run;
  run.status = meshfrac::run_program_initialized(
    {prm_file},
    {"meshfrac",
     "",
     &meshfrac::Simulation::declare_parameters,
     &meshfrac::Simulation::run_from_parameters,
     &meshfrac::Simulation::resume_from_parameters},
    run.error);

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  std::ofstream out("output");
  out << "exit status: " << run.status << '\n';
  if (!run.error.empty())
    {
      run.error =
        replace_all(run.error,
                    std::filesystem::path(prm_file).parent_path().string() +
                      "/",
                    "");
      out << run.error << '\n';
    }
  if (run.status == 0)
    {
      const std::filesystem::path summary_file =
        std::filesystem::path(output_directory_of(prm_file)) / "summary.json";
      boost::property_tree::read_json(summary_file.string(), run.summary);
      std::ifstream summary(summary_file);
      out << "summary.json:\n";
      static const std::regex skipped(
        "wall_time|per_second|time_.*_s\"|n_mpi_ranks|memory|bytes_per");
      for (std::string line; std::getline(summary, line);)
        if (!std::regex_search(line, skipped))
          out << pinned_summary_line(line) << '\n';
    }

  bool all_passed = true;
  for (const std::string &check : check_lines(prm_file))
    {
      const std::string result = evaluate(run, check);
      all_passed               = all_passed && (result == "passed");
      out << "check " << check << ": " << result << '\n';
    }
  if (!all_passed)
    out << "FAILED: a check of "
        << std::filesystem::path(prm_file).filename().string() << " failed\n";
  return all_passed ? 0 : 1;
}
