// The training configs' [min, max] ranges (train-expert's env, train-high's episodes) must have
// min <= max; the error names the file and key.

#include <catch2/catch.hpp>

#include <string>

#include "core/config.h"
#include "core/error.h"
#include "hrl/train_high_config.h"
#include "policy/train_expert_config.h"
#include "terrain/terrain_config.h"

namespace {

template <class Config>
std::string ErrorOf(const std::string& yaml) {
  try {
    mtac::config::LoadFromText<Config>(yaml, "bad.yaml");
  } catch (const mtac::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a range with min > max is an error naming the file and key", "[hrl][config]") {
  using mtac::policy::TrainExpertConfig;
  for (const char* key :
       {"commands.lin_vel_x_mps", "commands.lin_vel_y_mps", "commands.ang_vel_yaw_rad_per_s",
        "commands.heading_rad", "domain_rand.friction_range", "domain_rand.added_mass_range_kg",
        "init_state.joint_pos_scale"}) {
    const std::string section = std::string(key).substr(0, std::string(key).find('.'));
    const std::string name = std::string(key).substr(section.size() + 1);
    const std::string yaml = "env:\n  " + section + ":\n    " + name + ": [1.25, 0.5]\n";
    INFO(yaml);
    CHECK(ErrorOf<TrainExpertConfig>(yaml) ==
          "bad.yaml: env." + std::string(key) +
              ": expected a [min, max] pair with min <= max, got [1.25, 0.5]");
    // Equal bounds (a fixed value) are fine.
    CHECK(ErrorOf<TrainExpertConfig>("env:\n  " + section + ":\n    " + name + ": [0.75, 0.75]\n")
              .empty());
  }
  CHECK(ErrorOf<mtac::hrl::TrainHighConfig>("episodes: {tile_difficulty_range: [0.9, 0.1]}\n") ==
        "bad.yaml: episodes.tile_difficulty_range: expected a [min, max] pair with min <= max, "
        "got [0.9, 0.1]");
  // The element bounds still apply.
  CHECK(ErrorOf<mtac::hrl::TrainHighConfig>("episodes: {tile_difficulty_range: [0.1, 1.5]}\n")
            .find("tile_difficulty_range[1]: expected a number in [0, 1]") != std::string::npos);
}
