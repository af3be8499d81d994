// The meshfrac executable on mutated input: the entries of prm/demo.prm,
// on a small mesh and a few steps (the overrides below), each replaced in
// turn by the values of mutations() (its sign flipped, zero, huge, tiny,
// NaN, infinite, a word, empty), one mutation per run. Every run must end in
// one of two ways:
//   ran       exit status 0, summary.json in the output directory, nothing
//             on stderr but warnings ("meshfrac: warning: ...", e.g. the
//             supports of the small test mesh's flat cells);
//   rejected  a non-zero exit status, exactly one stderr line, starting
//             "meshfrac: error: ", and no summary.json;
// anything else is a failure: a signal (a crash), a timeout (a hang; each
// run gets 20 s against the 1-4 s it takes), running out of memory (each
// run gets 4 GB of address space; std::bad_alloc), an assertion or an MPI
// abort (more lines on stderr, or none). Of the mutations run, every 10th
// also runs under mpirun -np 2 with the same contract (mpirun's own notice of a
// non-zero exit status is not meshfrac's output: those lines of mpirun are not
// counted).
//
// ctest runs every 6th mutation (default_stride: the process start alone
// takes up to 1.5 s here); "input_fuzz.release 1" runs all of them.
//
// Not mutated: Solver/End time to huge values (a valid input that runs for
// as long as it asks) and Output directory (input_errors tests it; a
// mutation would make directories outside the test's own).

#include "application/meshfrac_process.h"
#include "tests.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace
{
  /// Every how many mutations ctest runs: the process start alone takes
  /// 0.3-1.5 s on a shared two-core machine.
  constexpr unsigned int default_stride = 6;

  /// An entry of a parameter file: its subsections and name joined by '/',
  /// and its value.
  struct Entry
  {
    std::string path;
    std::string value;
  };

  std::string
  trim(const std::string &text)
  {
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos)
      return "";
    return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
  }

  /// The "set" entries of the parameter file @p name, in their order.
  std::vector<Entry>
  read_entries(const std::string &name)
  {
    std::vector<Entry>       entries;
    std::vector<std::string> sections;
    std::istringstream       in(meshfrac_test::read_file(name));
    for (std::string line; std::getline(in, line);)
      {
        line = trim(line.substr(0, line.find('#')));
        if (line.rfind("subsection ", 0) == 0)
          sections.push_back(trim(line.substr(11)));
        else if (line == "end")
          sections.pop_back();
        else if (line.rfind("set ", 0) == 0)
          {
            const std::size_t equals = line.find('=');
            std::string       path;
            for (const std::string &section : sections)
              path += section + '/';
            entries.push_back({path + trim(line.substr(4, equals - 4)),
                               trim(line.substr(equals + 1))});
          }
      }
    return entries;
  }

  /// A parameter file that sets @p entries, each in its own subsections.
  std::string
  write_entries(const std::vector<Entry> &entries)
  {
    std::string text;
    for (const Entry &entry : entries)
      {
        std::string ends, path = entry.path;
        std::size_t slash;
        while ((slash = path.find('/')) != std::string::npos)
          {
            text += "subsection " + path.substr(0, slash) + '\n';
            ends += "end\n";
            path = path.substr(slash + 1);
          }
        text += "set " + path + " = " + entry.value + '\n' + ends;
      }
    return text;
  }

  /// The values that replace @p value: its sign flipped, zero, huge, tiny,
  /// NaN, infinite, a word, empty.
  std::vector<std::string>
  mutations(const std::string &value)
  {
    const std::string flipped =
      !value.empty() && value[0] == '-' ? value.substr(1) : '-' + value;
    return {flipped, "0", "1e300", "1e-300", "nan", "inf", "abc", ""};
  }

  /// How a run ended.
  struct Outcome
  {
    /// "ran", "rejected" or the failure ("signal 11", "timeout", ...).
    std::string kind;
    /// The first stderr line (for the failure report).
    std::string first_line;
    bool
    failed() const
    {
      return kind != "ran" && kind != "rejected";
    }
  };

  /// Whether @p line belongs to mpirun's notice that a rank exited with a
  /// non-zero status (which follows meshfrac's error line); an MPI_ABORT or
  /// a signal gives other lines.
  bool
  mpirun_exit_notice(const std::string &line)
  {
    static const std::regex notice(
      "-*|Primary job +terminated normally, but [0-9]+ process(es)? returned|"
      "a non-zero exit code\\. Per user-direction, the job has been "
      "aborted\\.|mpirun detected that one or more processes exited with "
      "non-zero status, thus causing|the job to be terminated\\. The first "
      "process to do so was:|  Process name: .*|  Exit code: .*");
    return std::regex_match(line, notice);
  }

  /// Run meshfrac (under mpirun with @p ranks > 1, with a time limit) on
  /// @p file whose output directory is @p directory, and classify the
  /// outcome.
  Outcome
  run_mutation(const std::string &file,
               const std::string &directory,
               const unsigned int ranks)
  {
    const meshfrac_test::ProcessResult result =
      meshfrac_test::run_meshfrac(file,
                                  "ulimit -v 4000000; timeout -k 5 20 " +
                                    (ranks > 1 ? "mpirun --oversubscribe -np " +
                                                   std::to_string(ranks) + ' ' :
                                                 std::string()));
    std::vector<std::string> lines;
    for (const std::string &line : result.stderr_lines)
      if ((ranks == 1 || !mpirun_exit_notice(line)) &&
          line.rfind("meshfrac: warning: ", 0) != 0)
        lines.push_back(line);
    const bool summary = std::filesystem::exists(
      std::filesystem::path(directory) / "summary.json");
    const int status = result.status;
    Outcome   outcome{"", lines.empty() ? "" : lines[0]};
    if (status == 124 || status == 137)
      outcome.kind = "timeout";
    else if (status > 128)
      outcome.kind = "signal " + std::to_string(status - 128);
    else if (status == 0 && summary && lines.empty())
      outcome.kind = "ran";
    else if (lines.size() == 1 &&
             lines[0].find("bad_alloc") != std::string::npos)
      outcome.kind = "out of memory";
    else if (status != 0 && !summary && lines.size() == 1 &&
             lines[0].rfind("meshfrac: error: ", 0) == 0)
      outcome.kind = "rejected";
    else
      outcome.kind = "status " + std::to_string(status) + ", " +
                     std::to_string(lines.size()) + " stderr lines" +
                     (summary ? ", summary.json" : "");
    return outcome;
  }
} // namespace

int
main(int argc, char **argv)
{
  meshfrac_test::Log log;
  // Run every stride-th mutation (the first argument; ctest passes none).
  const unsigned int stride = argc > 1 ? std::stoi(argv[1]) : default_stride;

  // demo.prm on a 40 mm tube with a coarse mesh and one or two steps.
  std::vector<Entry> base =
    read_entries(std::string(MESHFRAC_SOURCE_DIR) + "/prm/demo.prm");
  const std::map<std::string, std::string> overrides = {
    {"Geometry/Tube length", "0.04"},
    {"Geometry/Notch axial position", "0.02"},
    {"Geometry/Mesh/Cell size", "4e-3"},
    {"Geometry/Mesh/Far-field cell size", "8e-3"},
    {"Geometry/Mesh/Refined zone length", "0.01"},
    {"Solver/End time", "1e-8"},
    {"Output/Gauge points", "notch:0.02:0, upstream:0.01:0, back:0.02:180"},
    {"Explicit dynamics/Output interval", "0"}};
  for (Entry &entry : base)
    if (overrides.count(entry.path) > 0)
      entry.value = overrides.at(entry.path);

  std::map<std::string, unsigned int> counts;
  std::vector<std::string>            failures;
  unsigned int                        n = 0;
  for (unsigned int e = 0; e < base.size(); ++e)
    {
      if (base[e].path == "Output directory")
        continue;
      for (const std::string &value : mutations(base[e].value))
        {
          if (value == base[e].value ||
              (base[e].path == "Solver/End time" && value == "1e300"))
            continue;
          std::vector<Entry> entries  = base;
          entries[e].value            = value;
          const std::string directory = "fuzz_out";
          for (Entry &entry : entries)
            if (entry.path == "Output directory")
              entry.value = directory;
          std::ofstream("fuzz.prm") << write_entries(entries);
          const std::string name = base[e].path + " = '" + value + "'";
          for (const unsigned int ranks : {1u, 2u})
            {
              if (n % stride != 0 || (ranks == 2 && n % (10 * stride) != 0))
                continue;
              std::filesystem::remove_all(directory);
              const Outcome outcome =
                run_mutation("fuzz.prm", directory, ranks);
              ++counts[outcome.kind + (ranks == 2 ? " (2 ranks)" : "")];
              if (outcome.failed())
                failures.push_back(name + " on " + std::to_string(ranks) +
                                   " rank(s): " + outcome.kind + ": " +
                                   outcome.first_line);
            }
          ++n;
        }
    }

  log << n << " mutations of " << base.size() << " entries, every " << stride
      << "th run\n";
  for (const auto &[kind, count] : counts)
    log << "  " << kind << ": " << count << '\n';
  for (const std::string &failure : failures)
    log << "FAILURE " << failure << '\n';
  log.check(failures.empty(),
            "every mutation runs or is rejected with one error line");
  return log.status();
}
