// The trial plan: a trial is keyed by its cell and index, never by the sweep around it.

#include "eval/trial_plan.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "core/error.h"

namespace mtac::eval {
namespace {

// A terrain file's courses only: rows of two types at two scales, 4 realizations each, and a test
// map with 2 held-out courses and 3 courses in the band 0.25.
terrain::TerrainMap Courses() {
  terrain::TerrainMap map;
  for (const char* type : {"stairs", "bumpy"})
    for (double scale : {0.5, 1.0})
      for (int r = 0; r < 4; ++r) {
        terrain::Course c;
        c.terrain_type = type;
        c.difficulty_scale = scale;
        c.realization = r;
        c.name = std::string(type) + std::to_string(scale) + "_r" + std::to_string(r);
        map.courses.push_back(c);
      }
  for (int r = 0; r < 2; ++r) {
    terrain::Course c;
    c.terrain_type = "test_map";
    c.realization = r;
    map.courses.push_back(c);
  }
  for (int r = 0; r < 3; ++r) {
    terrain::Course c;
    c.terrain_type = "test_map_band";
    c.difficulty_scale = 0.25;
    c.realization = r;
    map.courses.push_back(c);
  }
  return map;
}

eval::SweepConfig Sweep(std::vector<std::string> row_policies, std::vector<std::string> types) {
  eval::SweepConfig c;
  c.seed = 3;
  c.policies = {{"a", "A", "a.h5"}, {"b", "B", "b.h5"}};
  c.rows.terrain_file = "rows.h5";
  c.rows.policies = std::move(row_policies);
  c.rows.terrain_types = std::move(types);
  c.rows.difficulty_scales = {0.5, 1.0};
  c.rows.velocities_mps = {0.75, 1.75};
  c.rows.num_trials = 6;
  c.test_map.terrain_file = "rows.h5";
  c.trial.start_jitter_y_m = 0.25;
  return c;
}

const eval::TrialSpec& Find(const std::vector<eval::TrialSpec>& plan, int policy,
                            const std::string& type, double scale, double v, int k) {
  for (const eval::TrialSpec& t : plan)
    if (t.policy == policy && t.terrain_type == type && t.velocity_mps == v && t.trial == k &&
        ((std::isnan(scale) && std::isnan(t.difficulty_scale)) || t.difficulty_scale == scale))
      return t;
  throw Error("no such trial");
}

}  // namespace

TEST_CASE("a trial's course and start depend on its cell and index, not on the sweep") {
  const std::map<std::string, terrain::TerrainMap> maps = {{"rows.h5", Courses()}};
  const auto both = eval::PlanTrials(Sweep({"a", "b"}, {"stairs", "bumpy"}), maps);
  const auto bumpy_b = eval::PlanTrials(Sweep({"b"}, {"bumpy"}), maps);
  REQUIRE(both.size() == 2u * 2 * 2 * 2 * 6);
  REQUIRE(bumpy_b.size() == 2u * 2 * 6);
  const terrain::TerrainMap map = Courses();
  for (double scale : {0.5, 1.0})
    for (double v : {0.75, 1.75})
      for (int k = 0; k < 6; ++k) {
        const eval::TrialSpec& alone = Find(bumpy_b, 1, "bumpy", scale, v, k);
        const eval::TrialSpec& in_both = Find(both, 1, "bumpy", scale, v, k);
        const eval::TrialSpec& other_policy = Find(both, 0, "bumpy", scale, v, k);
        CHECK(alone.course == in_both.course);
        CHECK(alone.start_y_offset_m == in_both.start_y_offset_m);
        // Paired: the other policy gets the same trial k.
        CHECK(other_policy.course == in_both.course);
        CHECK(other_policy.start_y_offset_m == in_both.start_y_offset_m);
        // Trial k runs realization k (cycling past the 4 realizations) of its type and scale.
        const terrain::Course& c = map.courses[in_both.course];
        CHECK(c.terrain_type == "bumpy");
        CHECK(c.difficulty_scale == scale);
        CHECK(c.realization == k % 4);
        CHECK(std::abs(in_both.start_y_offset_m) <= 0.25);
      }
  // Different cells draw different starts.
  CHECK(Find(both, 1, "bumpy", 0.5, 0.75, 0).start_y_offset_m !=
        Find(both, 1, "bumpy", 0.5, 1.75, 0).start_y_offset_m);
  CHECK(Find(both, 1, "bumpy", 0.5, 0.75, 0).start_y_offset_m !=
        Find(both, 1, "stairs", 0.5, 0.75, 0).start_y_offset_m);
}

TEST_CASE("test-map trials run the held-out courses and each band's own courses") {
  const std::map<std::string, terrain::TerrainMap> maps = {{"rows.h5", Courses()}};
  eval::SweepConfig c = Sweep({}, {"stairs"});
  c.test_map.policies = {"a"};
  c.test_map.velocities_mps = {1.0};
  c.test_map.num_trials = 3;
  c.test_map.difficulty_scales = {0.25};
  c.test_map.num_trials_per_band = 4;
  const auto plan = eval::PlanTrials(c, maps);
  REQUIRE(plan.size() == 7u);
  const terrain::TerrainMap map = Courses();
  for (int k = 0; k < 3; ++k) {
    const eval::TrialSpec& t = Find(plan, 0, "test_map", std::nan(""), 1.0, k);
    CHECK(map.courses[t.course].terrain_type == "test_map");
    CHECK(map.courses[t.course].realization == k % 2);
  }
  for (int k = 0; k < 4; ++k) {
    const eval::TrialSpec& t = Find(plan, 0, "test_map", 0.25, 1.0, k);
    CHECK(map.courses[t.course].terrain_type == "test_map_band");
    CHECK(map.courses[t.course].realization == k % 3);
  }
  c.test_map.difficulty_scales = {0.25, 0.5};
  CHECK_THROWS_WITH(eval::PlanTrials(c, maps),
                    Catch::Contains("rows.h5: no test-map course of type 'test_map_band' at "
                                    "difficulty scale 0.5 (test_map.difficulty_scales; the "
                                    "terrain config's test_map.bands makes them)"));
}

}  // namespace mtac::eval
