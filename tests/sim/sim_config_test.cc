// The sim config section loads strictly from YAML and round-trips.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "sim/sim_config.h"

namespace mtac::sim {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("sim config loads from YAML with units in the keys", "[sim]") {
  const auto c = config::LoadFromText<SimConfig>(
      "dt_s: 0.002\ndecimation: 10\nkp_Nm_per_rad: 60\ncontact:\n  stiffness_N_per_m: 2.0e5\n",
      "test.yaml");
  CHECK(c.dt_s == 0.002);
  CHECK(c.decimation == 10);
  CHECK(c.kp_Nm_per_rad == 60.0);
  CHECK(c.contact.stiffness_N_per_m == 2.0e5);
  CHECK(c.joint_names.size() == 12);
  CHECK(
      config::LoadFromText<SimConfig>(config::ToYaml(c), "round trip").contact.stiffness_N_per_m ==
      2.0e5);
}

TEST_CASE("bad sim config values give one-line errors", "[sim]") {
  CHECK_THROWS_WITH(config::LoadFromText<SimConfig>("dt_s: -1\n", "s.yaml"),
                    Contains("s.yaml: dt_s"));
  CHECK_THROWS_WITH(config::LoadFromText<SimConfig>("contact:\n  stifness: 1\n", "s.yaml"),
                    Contains("contact.stifness"));
  CHECK_THROWS_WITH(config::LoadFromText<SimConfig>("contact:\n  solver: magic\n", "s.yaml"),
                    Contains("contact.solver"));
  CHECK_THROWS_WITH(config::LoadFromText<SimConfig>("default_joint_pos_rad: [0, 1]\n", "s.yaml"),
                    Contains("default_joint_pos_rad: expected 12 values"));
}

}  // namespace
}  // namespace mtac::sim

namespace mtac::sim {
namespace {

TEST_CASE("configs/sim/anymal_c.yaml spells out the defaults", "[sim]") {
  config::LoadRequest request;
  request.config_path = std::string(MTAC_SOURCE_DIR) + "/configs/sim/anymal_c.yaml";
  const SimConfig loaded = config::Load<SimConfig>(request);
  CHECK(config::ToYaml(loaded) == config::ToYaml(SimConfig{}));
}

}  // namespace
}  // namespace mtac::sim
