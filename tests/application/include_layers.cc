// The layers of the library depend one way (doc/architecture.md, "Layers"):
// every #include <meshfrac/FOLDER/...> of the headers and sources of a folder
// names a folder of the same or a lower layer. The table below is the
// architecture; a header that reaches up (fracture/ including the EFG
// system, core/ including a driver) fails the test with the file and the
// include that does it.
//
// The drivers read the Parameters aggregate (application/parameters.h and
// application/solver_parameters.h, which include only the subsystems'
// parameter headers); nothing else of application/ is below them.

#include "tests.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace
{
  /// The folders each folder may include (besides itself), bottom up.
  const std::map<std::string, std::set<std::string>> &
  allowed_includes()
  {
    static const std::map<std::string, std::set<std::string>> allowed = {
      {"core", {}},
      {"geometry", {"core"}},
      {"efg", {"core", "geometry"}},
      {"material", {"core"}},
      {"loading", {"core"}},
      {"fracture", {"core", "geometry", "efg"}},
      {"postprocess", {"core", "geometry", "fracture"}},
      {"time_integration", {"core", "postprocess"}},
      {"efg_solid",
       {"core",
        "geometry",
        "efg",
        "material",
        "loading",
        "fracture",
        "postprocess",
        "time_integration"}},
      {"shell",
       {"core",
        "geometry",
        "material",
        "loading",
        "postprocess",
        "time_integration"}},
      {"drivers",
       {"core",
        "geometry",
        "efg",
        "material",
        "loading",
        "fracture",
        "postprocess",
        "time_integration",
        "efg_solid",
        "shell",
        "application/parameters.h",
        "application/solver_parameters.h"}},
      {"application",
       {"core",
        "geometry",
        "efg",
        "material",
        "loading",
        "fracture",
        "postprocess",
        "time_integration",
        "efg_solid",
        "shell",
        "drivers"}}};
    return allowed;
  }
} // namespace

int
main()
{
  meshfrac_test::Log log;
  namespace fs = std::filesystem;
  const fs::path     root(MESHFRAC_SOURCE_DIR);
  const std::regex   include(R"(#include <meshfrac/(([a-z_]+)/[a-z_0-9]+\.h)>)");
  std::set<std::string> folders_seen;
  unsigned int          n_files = 0;
  for (const auto *top : {"include/meshfrac", "source"})
    for (const auto &entry : fs::recursive_directory_iterator(root / top))
      {
        if (!entry.is_regular_file())
          continue;
        const std::string folder =
          fs::relative(entry.path(), root / top).begin()->string();
        if (folder == "main")
          continue;
        const auto rules = allowed_includes().find(folder);
        if (rules == allowed_includes().end())
          {
            log.check(false, "folder " + folder + " is in the table of layers");
            continue;
          }
        folders_seen.insert(folder);
        ++n_files;
        std::ifstream in(entry.path());
        for (std::string line; std::getline(in, line);)
          {
            std::smatch match;
            if (!std::regex_search(line, match, include))
              continue;
            const std::string target = match[2], header = match[1];
            if (target == folder || rules->second.count(target) ||
                rules->second.count(header))
              continue;
            log.check(false,
                      fs::relative(entry.path(), root).string() +
                        " includes " + header + " from a higher layer");
          }
      }
  log << folders_seen.size() << " folders of the library\n";
  log.check(folders_seen.size() == allowed_includes().size(),
            "every folder of the table has files");
  log.check(n_files > 100, "the library's files were read");
  return log.status();
}
