// The paper's reported completion rates: the shipped data file and strict loading.

#include "eval/paper_results.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "test_util.h"

using namespace mtac::eval;

TEST_CASE("configs/paper_results.yaml holds Tables I-III", "[eval][paper]") {
  const PaperResults paper =
      LoadPaperResults(std::string(MTAC_SOURCE_DIR) + "/configs/paper_results.yaml");
  REQUIRE(paper.results.size() == 24);
  int per_table[4] = {0, 0, 0, 0};
  for (const auto& r : paper.results) ++per_table[r.table];
  CHECK(per_table[1] == 8);
  CHECK(per_table[2] == 8);
  CHECK(per_table[3] == 8);
  // Spot checks against the .tex: first, hardest and a middle row of each table.
  const auto cr = [&](const char* label, const char* terrain, double scale, double v) {
    const auto r = FindPaperResult(paper, label, terrain, scale, v);
    REQUIRE(r.has_value());
    return r->completion_rate;
  };
  CHECK(cr("MTAC", "stairs", 0.5, 0.75) == 1.0);
  CHECK(cr("MTAC", "stairs", 1.0, 1.75) == 0.82);
  CHECK(cr("Generalized PPO", "stairs", 1.0, 1.75) == 0.13);
  CHECK(cr("MTAC", "bumpy", 1.0, 0.75) == 0.92);
  CHECK(cr("Generalized PPO", "bumpy", 0.5, 1.75) == 0.79);
  CHECK(cr("MTAC", "bumpy", 1.0, 1.75) == 0.34);
  CHECK(cr("MTAC", "steps", 0.5, 0.75) == 0.83);
  CHECK(cr("Generalized PPO", "steps", 1.0, 0.75) == 0.33);
  CHECK(cr("Generalized PPO", "steps", 1.0, 1.75) == 0.34);
  CHECK_FALSE(FindPaperResult(paper, "MTAC (integrated)", "stairs", 0.5, 0.75).has_value());
  CHECK_FALSE(FindPaperResult(paper, "MTAC", "stairs", 0.75, 0.75).has_value());
  CHECK(PaperTableOf("steps") == 3);
  CHECK(PaperTableOf("test_map") == 0);
}

TEST_CASE("A bad paper-results file is an error naming the file and key", "[eval][paper]") {
  mtac::testing::TempDir dir("paper_results");
  const auto path = dir / "paper.yaml";
  const std::string good =
      "{table: 1, policy_label: MTAC, terrain_type: stairs, difficulty_scale: 0.5, "
      "velocity_mps: 0.75, completion_rate: 1.0}";
  mtac::testing::WriteText(path, "results:\n  - " + good + "\n  - {table: 1, polcy_label: x}\n");
  CHECK_THROWS_WITH(LoadPaperResults(path),
                    Catch::Contains(path.string() + ": results[1].polcy_label: unknown key"));
  mtac::testing::WriteText(path,
                           "results:\n  - {table: 2, policy_label: MTAC, terrain_type: "
                           "stairs, difficulty_scale: 0.5, velocity_mps: 0.75}\n");
  CHECK_THROWS_WITH(LoadPaperResults(path),
                    Catch::Contains(path.string() + ": results[0].table: 2 does not hold"));
  mtac::testing::WriteText(path, "results:\n  - " + good + "\n  - " + good + "\n");
  CHECK_THROWS_WITH(LoadPaperResults(path),
                    Catch::Contains("results[1]: the same cell as results[0]"));
  mtac::testing::WriteText(path, "results:\n  - {completion_rate: 1.5}\n");
  CHECK_THROWS_WITH(LoadPaperResults(path),
                    Catch::Contains("results[0].completion_rate: expected a number in [0, 1]"));
  CHECK_THROWS_WITH(LoadPaperResults(dir / "missing.yaml"), Catch::Contains("missing.yaml"));
}
