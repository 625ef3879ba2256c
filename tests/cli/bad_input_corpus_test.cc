// The corpus of bad inputs (tests/data/bad_inputs.txt) through the real binary: every case exits
// with its status (1 for bad input, 2 for usage errors), never by a signal, prints exactly one line
// "mtac: error: ..." containing its expected text, and leaves the existing output as it was.

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

struct Case {
  int line = 0;
  std::string args, config, expected;
  int exit_code = 0;
};

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, '\t');) fields.push_back(field);
  return fields;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

std::vector<Case> ReadCorpus(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Case> cases;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = SplitTabs(line);
    REQUIRE(f.size() == 4);
    cases.push_back(
        {number, f[0], f[1] == "-" ? "" : Replace(f[1], "\\n", "\n"), f[3], std::stoi(f[2])});
  }
  return cases;
}

}  // namespace

TEST_CASE("every bad input in the corpus is one clear line and changes nothing", "[cli][corpus]") {
  const std::vector<Case> cases =
      ReadCorpus(fs::path(MTAC_SOURCE_DIR) / "tests/data/bad_inputs.txt");
  REQUIRE(cases.size() >= 60);
  mtac::testing::TempDir dir("cli_bad_inputs");
  mtac::testing::WriteTinyTerrainConfigs(dir.path());
  fs::create_directory(dir / "DIR");
  // The inputs the later stages need: a terrain, evaluation rows and two tiny policies.
  const auto run = [&](const std::string& args) {
    const auto r = mtac::testing::RunMtac(dir, args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  };
  run("terrain --config terrain.yaml --out t.h5 --no-picture");
  run("terrain --config rows.yaml --out rows.h5 --no-picture");
  for (const char* name : {"p", "q"}) {
    mtac::testing::WriteText(dir / "expert.yaml",
                             std::string("name: ") + name + "\nenv: {terrain: {file: t.h5}}\n");
    run(std::string("train-expert --quiet --profile smoke --config expert.yaml --out ") + name +
        ".h5");
  }

  int clear = 0;
  for (const Case& c : cases) {
    fs::remove(dir / "c.yaml");
    if (!c.config.empty()) mtac::testing::WriteText(dir / "c.yaml", c.config);
    mtac::testing::WriteText(dir / "out.h5", "the previous output");
    const std::string args = Replace(
        Replace(Replace(Replace(c.args, "OUTDIR", "outdir"), "OUT", "out.h5"), "CONFIG", "c.yaml"),
        "--config DIR", "--config DIR");
    const auto r = mtac::testing::RunMtac(dir, args);
    INFO("bad_inputs.txt line " << c.line << ": mtac " << args << "\nstderr: " << r.err
                                << "stdout: " << r.out);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == c.exit_code);
    CHECK(mtac::testing::Lines(r.err) == 1);
    CHECK(r.err.rfind("mtac: error: ", 0) == 0);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(mtac::testing::ReadText(dir / "out.h5") == "the previous output");
    CHECK_FALSE(fs::exists(dir / "outdir"));
    CHECK_FALSE(fs::exists(dir / "out.h5.lock"));
    clear += r.signal == 0 && r.exit_code == c.exit_code && mtac::testing::Lines(r.err) == 1 &&
             r.err.find(c.expected) != std::string::npos;
  }
  CHECK(clear == static_cast<int>(cases.size()));
}
