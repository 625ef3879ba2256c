#include "core/config.h"

#include <catch2/catch.hpp>

#include "test_util.h"

namespace {

using mtac::config::Check;

struct GridSection {
  int num_rows = 10;
  double tile_length_m = 8.0;
  template <class V>
  void Visit(V& v) {
    v("num_rows", num_rows, Check::Positive());
    v("tile_length_m", tile_length_m, Check::Positive());
  }
};

struct ExampleConfig {
  uint64_t seed = 1;
  std::string layout = "curriculum";
  bool enabled = true;
  double fraction = 0.5;
  std::vector<double> scales = {0.5, 1.0};
  GridSection grid;
  std::vector<GridSection> extra;
  template <class V>
  void Visit(V& v) {
    v("seed", seed);
    v("layout", layout, Check::OneOf({"curriculum", "eval_rows"}));
    v("enabled", enabled);
    v("fraction", fraction, Check::Range(0.0, 1.0));
    v("scales", scales, Check::NonNegative());
    v("grid", grid);
    v("extra", extra);
  }
  std::string Validate() const {
    return grid.num_rows > 100 ? "grid.num_rows: expected at most 100 rows" : "";
  }
};

ExampleConfig FromText(const std::string& text) {
  return mtac::config::LoadFromText<ExampleConfig>(text, "test.yaml");
}

}  // namespace

TEST_CASE("Keys not set keep their in-code defaults", "[core][config]") {
  const ExampleConfig c = FromText("grid: {num_rows: 3}\n");
  CHECK(c.grid.num_rows == 3);
  CHECK(c.grid.tile_length_m == 8.0);
  CHECK(c.seed == 1);
  CHECK(c.layout == "curriculum");
  const ExampleConfig empty = FromText("");
  CHECK(empty.grid.num_rows == 10);
}

TEST_CASE("Strict loading: each error is one line naming source, key, expectation and value",
          "[core][config]") {
  CHECK_THROWS_WITH(FromText("grid: {num_rows: -3}"),
                    "test.yaml: grid.num_rows: expected a positive integer, got -3");
  CHECK_THROWS_WITH(FromText("grid: {num_rows: 2.5}"),
                    "test.yaml: grid.num_rows: expected a positive integer, got 2.5");
  CHECK_THROWS_WITH(FromText("grid: {num_colz: 2}"),
                    Catch::StartsWith("test.yaml: grid.num_colz: unknown key"));
  CHECK_THROWS_WITH(FromText("fraction: 1.5"),
                    "test.yaml: fraction: expected a number in [0, 1], got 1.5");
  CHECK_THROWS_WITH(FromText("fraction: abc"),
                    "test.yaml: fraction: expected a number in [0, 1], got abc");
  CHECK_THROWS_WITH(FromText("layout: grid"),
                    "test.yaml: layout: expected one of {curriculum, eval_rows}, got grid");
  CHECK_THROWS_WITH(FromText("enabled: maybe"),
                    "test.yaml: enabled: expected true or false, got maybe");
  CHECK_THROWS_WITH(FromText("scales: 3"), "test.yaml: scales: expected a list, got 3");
  CHECK_THROWS_WITH(
      FromText("scales: [1, -2]"),
      "test.yaml: scales[1]: expected a non-negative number (at most 1e9 in magnitude), got -2");
  CHECK_THROWS_WITH(FromText("grid: 5"), "test.yaml: grid: expected a map, got 5");
  CHECK_THROWS_WITH(FromText("seed: -1"),
                    "test.yaml: seed: expected a non-negative integer, got -1");
  CHECK_THROWS_WITH(FromText("extra: [{num_rows: 0}]"),
                    "test.yaml: extra[0].num_rows: expected a positive integer, got 0");
  CHECK_THROWS_WITH(FromText("grid: {num_rows: 101}"),
                    "test.yaml: grid.num_rows: expected at most 100 rows");
  CHECK_THROWS_WITH(FromText("grid: [1"), Catch::StartsWith("test.yaml: YAML syntax error"));
}

TEST_CASE("Layers apply in order: defaults, profile section, experiment file, --set",
          "[core][config]") {
  mtac::testing::TempDir dir("config_layers");
  mtac::testing::WriteText(
      dir / "profile.yaml",
      "terrain:\n  grid: {num_rows: 2, tile_length_m: 4}\n  fraction: 0.1\ntrain_high: {x: 1}\n");
  mtac::testing::WriteText(dir / "experiment.yaml", "grid: {num_rows: 5}\nseed: 9\n");
  mtac::config::LoadRequest request;
  request.config_path = dir / "experiment.yaml";
  request.profile_path = dir / "profile.yaml";
  request.profile_section = "terrain";
  request.sets = {"grid.num_rows=7", "scales=[2, 3]"};
  const auto c = mtac::config::Load<ExampleConfig>(request);
  CHECK(c.grid.num_rows == 7);         // --set wins
  CHECK(c.grid.tile_length_m == 4.0);  // profile, not overridden
  CHECK(c.fraction == 0.1);            // profile
  CHECK(c.seed == 9);                  // experiment
  CHECK(c.scales == std::vector<double>{2.0, 3.0});
}

TEST_CASE("Missing files and bad --set overrides are clear errors", "[core][config]") {
  mtac::testing::TempDir dir("config_errors");
  mtac::config::LoadRequest request;
  request.config_path = dir / "nope.yaml";
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::Contains("nope.yaml: cannot open file (No such file or directory)"));
  mtac::testing::WriteText(dir / "ok.yaml", "seed: 3\n");
  request.config_path = dir / "ok.yaml";
  request.sets = {"grid.num_rows"};
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    "--set grid.num_rows: expected key.path=value");
  request.sets = {"grid.num_rows=-1"};
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    "--set grid.num_rows=-1: grid.num_rows: expected a positive integer, got -1");
  request.sets = {"grid.bogus=1"};
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::StartsWith("--set grid.bogus=1: grid.bogus: unknown key"));
}

TEST_CASE("The resolved config written as YAML reads back to the same config", "[core][config]") {
  ExampleConfig c = FromText(
      "seed: 12\nfraction: 0.1\nscales: [0.25, 3]\ngrid: {num_rows: 4}\n"
      "extra: [{num_rows: 2, tile_length_m: 0.3}]\nlayout: eval_rows\nenabled: false\n");
  const std::string yaml = mtac::config::ToYaml(c);
  const ExampleConfig back = FromText(yaml);
  CHECK(mtac::config::ToYaml(back) == yaml);
  CHECK(back.fraction == 0.1);
  CHECK(back.extra.size() == 1);
  CHECK(back.extra[0].tile_length_m == 0.3);
  CHECK_FALSE(back.enabled);
  CHECK(back.layout == "eval_rows");
}

namespace {

struct Margins {
  double left_m = 0.0;
  double right_m = 0.5;
  template <class V>
  void Visit(V& v) {
    v("left_m", left_m);
    v("right_m", right_m);
  }
  bool operator==(const Margins&) const = default;
};

struct GrownSection {  // ExampleConfig's grid, after a later version added `margins`
  int num_rows = 10;
  double tile_length_m = 8.0;
  Margins margins;
  template <class V>
  void Visit(V& v) {
    v("num_rows", num_rows, Check::Positive());
    v("tile_length_m", tile_length_m, Check::Positive());
    v("margins", margins, Check::OmittedAtDefault());
  }
};

struct WronglyOmitted {
  double scale = 0.5;
  template <class V>
  void Visit(V& v) {
    v("scale", scale, Check::OmittedAtDefault());
  }
};

}  // namespace

TEST_CASE("A section omitted at its default leaves the written config as it was before it",
          "[core][config]") {
  GridSection before;
  before.num_rows = 4;
  auto after = mtac::config::LoadFromText<GrownSection>("num_rows: 4\n", "test.yaml");
  CHECK(mtac::config::ToYaml(after) == mtac::config::ToYaml(before));
  // Any value other than the section's in-class defaults is written, and reads back.
  after =
      mtac::config::LoadFromText<GrownSection>("num_rows: 4\nmargins: {right_m: 0.7}\n", "t.yaml");
  const std::string yaml = mtac::config::ToYaml(after);
  CHECK(yaml.find("margins:") != std::string::npos);
  CHECK(mtac::config::LoadFromText<GrownSection>(yaml, "again.yaml").margins.right_m == 0.7);
  // A scalar's default is not known to the writer: refused rather than compared with 0.
  CHECK_THROWS_WITH(mtac::config::ToYaml(WronglyOmitted{}),
                    "config: scale: Check::OmittedAtDefault() needs a section with operator==");
}

TEST_CASE("A key given twice and a config that is not a regular file are errors",
          "[core][config]") {
  mtac::testing::TempDir dir("config_duplicates");
  mtac::config::LoadRequest request;
  // The duplicate's value is invalid too: without the check it would never be looked at.
  mtac::testing::WriteText(dir / "twice.yaml", "seed: 3\ngrid:\n  num_rows: 2\n  num_rows: -5\n");
  request.config_path = dir / "twice.yaml";
  CHECK_THROWS_WITH(
      mtac::config::Load<ExampleConfig>(request),
      Catch::EndsWith("twice.yaml: key 'num_rows' at line 4 repeats the one at line 3"));
  mtac::testing::WriteText(dir / "top.yaml", "seed: 3\nfraction: 0.2\nseed: 4\n");
  request.config_path = dir / "top.yaml";
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::Contains("key 'seed' at line 3 repeats the one at line 1"));
  // The same key in two different mappings is fine.
  mtac::testing::WriteText(dir / "nested.yaml", "seed: 3\ngrid: {num_rows: 2}\n");
  request.config_path = dir / "nested.yaml";
  CHECK(mtac::config::Load<ExampleConfig>(request).grid.num_rows == 2);
  // A directory (read as an empty file before) and a profile that is one.
  request.config_path = dir.path();
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::EndsWith("not a regular file (a directory); expected a YAML file"));
  request.config_path = dir / "nested.yaml";
  request.profile_path = dir.path();
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::Contains("not a regular file (a directory)"));
}

TEST_CASE("An unknown section in a profile is an error naming it", "[core][config]") {
  mtac::testing::TempDir dir("config_profile_sections");
  mtac::testing::WriteText(dir / "exp.yaml", "seed: 3\n");
  mtac::testing::WriteText(dir / "profile.yaml", "terrain: {}\ntrain_exprt: {seed: 4}\n");
  mtac::config::LoadRequest request;
  request.config_path = dir / "exp.yaml";
  request.profile_path = dir / "profile.yaml";
  request.profile_section = "train_expert";
  CHECK_THROWS_WITH(mtac::config::Load<ExampleConfig>(request),
                    Catch::EndsWith("profile.yaml: train_exprt: unknown section (known sections: "
                                    "terrain, train_expert, train_high, evaluate)"));
  mtac::testing::WriteText(dir / "profile.yaml", "train_expert: {seed: 4}\nevaluate: {}\n");
  CHECK(mtac::config::Load<ExampleConfig>(request).seed == 3);  // the experiment file wins
}
