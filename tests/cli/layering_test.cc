// The layering the README states ("Modules depend one way: core <- terrain <- ... <- cli") holds
// in the sources and in the build: no file includes a header of a module later in that order, and
// each module's CMake target links exactly the modules its files include (mtac_env_api, the
// header-only environment interface, counts as env).

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = MTAC_SOURCE_DIR;

// The module order from the README's one line, e.g. "core <- terrain <- sim".
std::vector<std::string> ReadmeOrder() {
  const std::string readme = mtac::testing::ReadText(kSource / "README.md");
  const std::regex line(R"(Modules depend one way: ([a-z <-]+)\.)");
  std::smatch m;
  REQUIRE(std::regex_search(readme, m, line));
  std::vector<std::string> order;
  std::istringstream words(m[1].str());
  for (std::string w; words >> w;)
    if (w != "<-") order.push_back(w);
  return order;
}

// Modules included by the files of src/<module>/ ("module/file.h"), itself excluded.
std::set<std::string> IncludedModules(const std::string& module,
                                      const std::set<std::string>& modules,
                                      std::vector<std::string>& files_out) {
  std::set<std::string> included;
  const std::regex include(R"(#include "([a-z_]+)/)");
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "src" / module)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    const std::string text = mtac::testing::ReadText(entry.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), include);
         it != std::sregex_iterator(); ++it) {
      const std::string target = (*it)[1].str();
      if (target == module || !modules.count(target)) continue;
      included.insert(target);
      files_out.push_back(fs::relative(entry.path(), kSource).string() + " -> " + target);
    }
  }
  return included;
}

// Modules that mtac_<module>'s target_link_libraries calls name (all of them).
std::set<std::string> LinkedModules(const std::string& module) {
  const std::string cmake = mtac::testing::ReadText(kSource / "src" / module / "CMakeLists.txt");
  const std::regex call("target_link_libraries\\(\\s*mtac_" + module + R"(\s([^)]*)\))");
  const std::regex name(R"(mtac_([a-z_]+))");
  std::set<std::string> linked;
  int calls = 0;
  for (auto c = std::sregex_iterator(cmake.begin(), cmake.end(), call); c != std::sregex_iterator();
       ++c, ++calls) {
    const std::string args = (*c)[1].str();
    for (auto it = std::sregex_iterator(args.begin(), args.end(), name);
         it != std::sregex_iterator(); ++it)
      linked.insert((*it)[1].str() == "env_api" ? "env" : (*it)[1].str());
  }
  if (module != "core") REQUIRE(calls > 0);
  linked.erase(module);
  return linked;
}

}  // namespace

TEST_CASE("every module includes only modules before it in the README's order") {
  const std::vector<std::string> order = ReadmeOrder();
  REQUIRE(order.size() >= 10);
  const std::set<std::string> modules(order.begin(), order.end());
  // Every source folder is in the order, and every module in the order has a folder.
  for (const auto& entry : fs::directory_iterator(kSource / "src"))
    if (entry.is_directory()) CHECK(modules.count(entry.path().filename().string()) == 1);
  std::map<std::string, int> rank;
  for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = static_cast<int>(i);
  for (const std::string& module : order) {
    REQUIRE(fs::is_directory(kSource / "src" / module));
    std::vector<std::string> edges;
    IncludedModules(module, modules, edges);
    for (const std::string& edge : edges) {
      const std::string target = edge.substr(edge.rfind(' ') + 1);
      INFO(edge);
      CHECK(rank.at(target) < rank.at(module));
    }
  }
}

TEST_CASE("each module's CMake target links exactly the modules it includes") {
  const std::vector<std::string> order = ReadmeOrder();
  const std::set<std::string> modules(order.begin(), order.end());
  for (const std::string& module : order) {
    std::vector<std::string> edges;
    const std::set<std::string> included = IncludedModules(module, modules, edges);
    const std::set<std::string> linked = LinkedModules(module);
    INFO("module " << module);
    CHECK(included == linked);
  }
}
