// A policy file written before contact.method existed plays with the contact it was trained with
// (capsules sampled as spheres, the LU solve), and a file that records the method keeps it.

#include <catch2/catch.hpp>

#include <string>

#include "core/config.h"
#include "core/hdf5_file.h"
#include "policy/policy_file.h"
#include "sim/robot_model.h"

namespace {

TEST_CASE("a policy file without contact.method loads with the legacy method", "[policy]") {
  const std::string file = std::string(MTAC_SOURCE_DIR) + "/tests/data/env_state_layout1.h5";
  // Read independently: the stored config text has no method key.
  const std::string stored = mtac::h5::Reader(file).GetStringAttribute("/", "config_yaml");
  CHECK(stored.find("method") == std::string::npos);
  const mtac::policy::LoadedPolicy p = mtac::policy::LoadPolicy(file);
  CHECK(p.config.sim.contact.method == mtac::sim::ContactMethodConfig::Legacy());
  // Its stored config is written back as it was (its identity holds).
  CHECK(mtac::config::ToYaml(p.config).find("method") == std::string::npos);
  // A fresh config with the same text would get the new default instead.
  const auto fresh = mtac::config::LoadFromText<mtac::policy::TrainExpertConfig>(stored, "fresh");
  CHECK(fresh.sim.contact.method.capsules == "segment");
  CHECK(fresh.sim.contact.method.implicit_solve == "cholesky");
}

}  // namespace
