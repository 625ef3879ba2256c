// The `mtac terrain` command end to end: output written, and for bad input a one-line error, a
// non-zero exit status and an existing output left untouched.

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "cli/cli_run.h"
#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "test_util.h"

namespace {

using mtac::testing::Lines;
using mtac::testing::RunResult;

RunResult Run(const mtac::testing::TempDir& dir, const std::string& args) {
  return mtac::testing::RunMtac(std::filesystem::current_path(), args, dir.path());
}

const char* kSmall =
    "seed: 2\ncurriculum:\n  num_rows: 2\n  num_cols: 2\nraster: {border_size_m: 1}\n";

}  // namespace

TEST_CASE("mtac terrain writes the artifact, its picture and provenance", "[cli][terrain]") {
  mtac::testing::TempDir dir("cli_terrain_ok");
  mtac::testing::WriteText(dir / "t.yaml", kSmall);
  const auto out = dir / "sub" / "t.h5";
  const RunResult r = Run(dir, "terrain --config " + (dir / "t.yaml").string() + " --out " +
                                   out.string() + " --set curriculum.num_cols=3");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("terrain: wrote") == 0);
  CHECK(std::filesystem::exists(dir / "sub" / "t.png"));
  const auto p = mtac::ReadProvenance(mtac::h5::Reader(out));
  CHECK(p.schema == "mtac.terrain");
  CHECK(p.seed == 2);
  CHECK(p.config_yaml.find("num_cols: 3") != std::string::npos);
}

TEST_CASE("mtac terrain config errors: one line, exit 1, previous output untouched",
          "[cli][terrain]") {
  mtac::testing::TempDir dir("cli_terrain_errors");
  const auto out = dir / "t.h5";
  mtac::testing::WriteText(out, "previous artifact");
  const auto config = (dir / "t.yaml").string();
  const std::string tail = " --out " + out.string();
  struct Case {
    std::string yaml;
    std::string extra;
    std::string message;
  };
  const Case cases[] = {
      {"curriculum: {num_rows: -3}\n", "",
       config + ": curriculum.num_rows: expected an integer in [1, 100], got -3"},
      {"curriculum: {num_rowz: 3}\n", "", config + ": curriculum.num_rowz: unknown key"},
      {"curriculum: {num_rows: many}\n", "",
       config + ": curriculum.num_rows: expected an integer in [1, 100], got many"},
      {"raster: {horizontal_scale_m: 0}\n", "",
       config +
           ": raster.horizontal_scale_m: expected a positive number (at most 1e9 in magnitude), "
           "got 0"},
      {kSmall, " --set curriculum.num_rows", "--set curriculum.num_rows: expected key.path=value"},
      {kSmall, " --set curriculum.num_rows=0",
       "--set curriculum.num_rows=0: curriculum.num_rows: expected an integer in [1, 100], got 0"},
      {kSmall, " --profile " + (dir / "missing_profile.yaml").string(),
       (dir / "missing_profile.yaml").string() + ": cannot open file"},
  };
  for (const Case& c : cases) {
    mtac::testing::WriteText(dir / "t.yaml", c.yaml);
    const RunResult r = Run(dir, "terrain --config " + config + tail + c.extra);
    INFO(c.yaml << c.extra << " -> " << r.err);
    CHECK(r.exit_code == 1);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.rfind("mtac: error: " + c.message, 0) == 0);
    CHECK(mtac::testing::ReadText(out) == "previous artifact");
    CHECK_FALSE(std::filesystem::exists(dir / "t.h5.tmp"));
  }
  const RunResult missing = Run(dir, "terrain --config " + (dir / "none.yaml").string() + tail);
  CHECK(missing.exit_code == 1);
  CHECK(missing.err == "mtac: error: " + (dir / "none.yaml").string() +
                           ": cannot open file (No such file or directory)\n");
  CHECK(mtac::testing::ReadText(out) == "previous artifact");
}

TEST_CASE("mtac usage errors exit with 2 and one line, and --help documents the options", "[cli]") {
  mtac::testing::TempDir dir("cli_usage");
  for (const char* args :
       {"", "no-such-stage", "terrain --out x.h5" /* --config is required */,
        "terrain --config c.yaml --out x.h5 --bogus", "train-expert --config c.yaml --threads 0"}) {
    INFO(args);
    const RunResult r = Run(dir, args);
    CHECK(r.exit_code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.rfind("mtac: error: ", 0) == 0);
  }
  const RunResult help = Run(dir, "terrain --help");
  CHECK(help.exit_code == 0);
  for (const char* option :
       {"--config", "--profile", "--set", "--out", "--picture", "--print-config"})
    CHECK(help.out.find(option) != std::string::npos);
}

TEST_CASE("the --print-config flag prints the resolved config and runs nothing, for every stage",
          "[cli]") {
  mtac::testing::TempDir dir("cli_print_config");
  const std::string source = MTAC_SOURCE_DIR;
  const mtac::testing::WorkingDirectory in_source(source);  // profiles are found from there
  mtac::testing::WriteText(dir / "t.yaml", kSmall);
  mtac::testing::WriteText(dir / "existing.h5", "previous output");
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"terrain --config " + (dir / "t.yaml").string(), "curriculum:"},
      {"train-expert --config " + source + "/configs/experts/flat.yaml --profile smoke", "ppo:"},
      {"train-high --config " + source + "/configs/high_level.yaml --profile smoke", "controller:"},
      {"evaluate --config " + source + "/configs/sweeps/paper.yaml --profile smoke", "trial:"}};
  for (const auto& [command, key] : commands) {
    for (const std::string& out : {(dir / "new.h5").string(), (dir / "existing.h5").string()}) {
      INFO(command << " --out " << out);
      const RunResult r = Run(dir, command + " --out " + out + " --print-config");
      INFO(r.err);
      CHECK(r.exit_code == 0);
      CHECK(r.out.find(key) != std::string::npos);
      CHECK(r.err.empty());
      CHECK_FALSE(std::filesystem::exists(dir / "new.h5"));
      CHECK(mtac::testing::ReadText(dir / "existing.h5") == "previous output");
    }
  }
}

TEST_CASE("NaN, infinities and absurd durations on the command line are usage errors", "[cli]") {
  mtac::testing::TempDir dir("cli_numbers");
  const std::string play = "play --policy p.h5 --out o.h5 ";
  for (const std::string& args :
       {play + "--duration nan", play + "--duration inf", play + "--duration 1e9",
        play + "--command nan 0 0", play + "--command 1 0 -inf", play + "--heading nan",
        std::string("bench sim --seconds nan")}) {
    INFO(args);
    const RunResult r = Run(dir, args);
    CHECK(r.exit_code == 2);
    CHECK(Lines(r.err) == 1);
  }
  CHECK(Run(dir, play + "--duration nan").err.find("expected a finite number, got 'nan'") !=
        std::string::npos);
}
