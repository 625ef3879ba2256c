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

TEST_CASE("contact.method: new default, legacy for stored configs without it, errors", "[sim]") {
  // A config file without the section gets the defaults: capsules as capsules, Cholesky.
  const auto fresh = config::LoadFromText<SimConfig>("dt_s: 0.005\n", "fresh.yaml");
  CHECK(fresh.contact.method.capsules == "segment");
  CHECK(fresh.contact.method.implicit_solve == "cholesky");
  // A config stored in an artifact before the section existed meant the legacy method.
  const auto stored = config::LoadStoredConfig<SimConfig>("dt_s: 0.005\n", "policy.h5:/config");
  CHECK(stored.contact.method == ContactMethodConfig::Legacy());
  CHECK(stored.contact.method.capsules == "sampled_spheres");
  CHECK(stored.contact.method.implicit_solve == "lu");
  // The legacy method is written as before (no key, so old fingerprints hold), the default is
  // written out, and both read back as themselves.
  const std::string legacy_yaml = config::ToYaml(stored);
  CHECK(legacy_yaml.find("method") == std::string::npos);
  CHECK(legacy_yaml == config::ToYaml(config::LoadStoredConfig<SimConfig>(legacy_yaml, "again")));
  const std::string fresh_yaml = config::ToYaml(fresh);
  CHECK(fresh_yaml.find("capsules: \"segment\"") != std::string::npos);
  CHECK(config::LoadStoredConfig<SimConfig>(fresh_yaml, "stored").contact.method ==
        fresh.contact.method);
  // A stored config may still name the method explicitly.
  CHECK(config::LoadStoredConfig<SimConfig>(
            "contact:\n  method: {capsules: segment, implicit_solve: lu}\n", "s")
            .contact.method.implicit_solve == "lu");
  CHECK_THROWS_WITH(
      config::LoadFromText<SimConfig>("contact:\n  method: {capsules: cylinders}\n", "s.yaml"),
      Contains("s.yaml: contact.method.capsules"));
  CHECK_THROWS_WITH(
      config::LoadFromText<SimConfig>("contact:\n  method: {implicit_solve: qr}\n", "s.yaml"),
      Contains("contact.method.implicit_solve"));
  // Segment capsules need the trimesh surface.
  SimConfig bilinear = fresh;
  bilinear.contact.terrain_surface = "bilinear";
  CHECK_THAT(bilinear.Validate(), Contains("contact.method.capsules"));
  bilinear.contact.method.capsules = "sampled_spheres";
  CHECK(bilinear.Validate().empty());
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
