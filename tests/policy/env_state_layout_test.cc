// Environment state written in layout 1 (before 2026-12-17: per-robot scalars packed into the
// unnamed columns of /env_state/robot_scalars and /env_state/sim/scalars) still loads, and gives
// the same state as its layout-2 rewrite (one named dataset per quantity). The layout-1 file is
// tests/data/env_state_layout1.h5, a 4-robot policy file written by the earlier code (git
// d9af8e0: 2 iterations of a tiny expert on the plane).

#include <catch2/catch.hpp>

#include <memory>

#include "core/hdf5_file.h"
#include "env/locomotion_env.h"
#include "policy/policy_file.h"
#include "sim/robot_model.h"
#include "test_util.h"

namespace {

using mtac::h5::Reader;

std::vector<double> Column(const std::vector<double>& matrix, size_t width, size_t column) {
  std::vector<double> out;
  for (size_t i = column; i < matrix.size(); i += width) out.push_back(matrix[i]);
  return out;
}

}  // namespace

TEST_CASE("layout-1 environment state loads and equals its named rewrite", "[policy][resume]") {
  mtac::testing::TempDir dir("env_state_layout");
  const mtac::testing::WorkingDirectory in_source(MTAC_SOURCE_DIR);  // the URDF's relative path
  const std::filesystem::path old_file = "tests/data/env_state_layout1.h5";
  const mtac::policy::LoadedPolicy policy = mtac::policy::LoadPolicy(old_file);
  const auto model =
      std::make_shared<const mtac::sim::RobotModel>(mtac::sim::LoadRobotModel(policy.config.sim));
  const Reader old_reader(old_file);
  REQUIRE(old_reader.Has("/env_state/robot_scalars"));
  REQUIRE_FALSE(old_reader.HasAttribute("/env_state", "layout_version"));

  // Load layout 1, write layout 2, load that into a second environment and write it again.
  mtac::env::LocomotionEnv first(policy.config.env, model, nullptr, policy.config.seed, 2);
  first.LoadState(old_reader, "/env_state");
  const auto once = dir / "once.h5", twice = dir / "twice.h5";
  {
    mtac::h5::Writer w(once);
    first.SaveState(w, "/env_state");
    w.Commit();
  }
  mtac::env::LocomotionEnv second(policy.config.env, model, nullptr, policy.config.seed + 1, 2);
  second.LoadState(Reader(once), "/env_state");
  {
    mtac::h5::Writer w(twice);
    second.SaveState(w, "/env_state");
    w.Commit();
  }
  const Reader a(once), b(twice);
  CHECK(a.GetIntAttribute("/env_state", "layout_version") == 2);
  CHECK_FALSE(a.Has("/env_state/robot_scalars"));
  for (const char* name :
       {"/env_state/robot/level", "/env_state/robot/episode_step", "/env_state/robot/origin_G_m",
        "/env_state/robot/command/lin_vel_x_mps", "/env_state/robot/start_yaw_rad",
        "/env_state/sim/friction", "/env_state/sim/added_base_mass_kg", "/env_state/sim/q",
        "/env_state/rng/cached_normal", "/env_state/joint_vel"}) {
    INFO(name);
    CHECK(a.ReadArray<double>(name).data == b.ReadArray<double>(name).data);
  }
  CHECK(a.ReadArray<uint64_t>("/env_state/rng/state").data ==
        b.ReadArray<uint64_t>("/env_state/rng/state").data);
  CHECK(a.ReadArray<float>("/env_state/observations").data ==
        b.ReadArray<float>("/env_state/observations").data);

  // The named values are the old columns, read by an independent route.
  const auto scalars = old_reader.ReadArray<double>("/env_state/robot_scalars").data;
  CHECK(a.ReadArray<double>("/env_state/rng/cached_normal").data == Column(scalars, 15, 1));
  CHECK(a.ReadArray<double>("/env_state/robot/command/lin_vel_x_mps").data ==
        Column(scalars, 15, 7));
  CHECK(a.ReadArray<double>("/env_state/robot/episode_step").data == Column(scalars, 15, 12));
  CHECK(a.ReadArray<uint64_t>("/env_state/rng/state").data ==
        old_reader.ReadArray<uint64_t>("/env_state/rng_state").data);
  const auto sim = old_reader.ReadArray<double>("/env_state/sim/scalars").data;
  CHECK(a.ReadArray<double>("/env_state/sim/time_s").data == Column(sim, 7, 2));
  CHECK(a.ReadArray<double>("/env_state/sim/num_steps").data == Column(sim, 7, 3));
}
