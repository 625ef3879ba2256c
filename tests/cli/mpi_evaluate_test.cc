// `mpirun -np N mtac evaluate` (docs/cluster.md) through the real binary and OpenMPI's mpirun:
// 2 and 3 ranks write the file one process writes (every dataset, the fingerprint), a failure
// ends every rank with one error line and leaves nothing, and commands that do not divide their
// work refuse to run under mpirun (the trainings: mpi_train_test.cc). Skipped when mtac was built
// without MPI. CI runs as root, which mpirun refuses unless told: the test tells it in its own
// command lines only (cli_run.h).

#include <catch2/catch.hpp>

#include <string>

#include "cli/cli_run.h"
#include "core/hdf5_file.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

struct Folder {
  mtac::testing::TempDir dir{"cli_mpi_evaluate"};
  Folder() {
    mtac::testing::WriteTinyTerrainConfigs(dir.path());
    mtac::testing::WriteText(dir / "expert.yaml",
                             "name: tiny\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
    // 2 speeds x 3 trials of one bumpy cell.
    mtac::testing::WriteText(
        dir / "sweep.yaml",
        "name: tiny\npolicies: [{name: p, label: P, file: artifacts/policies/tiny.h5}]\n"
        "rows: {terrain_file: artifacts/terrain/rows.h5, policies: [p], terrain_types: [bumpy],\n"
        "       difficulty_scales: [1.0], velocities_mps: [0.5, 1.0], num_trials: 3}\n"
        "trial: {time_budget_factor: 0.1}\n");
    for (const char* args :
         {"terrain --config terrain.yaml --out artifacts/terrain/t.h5 --no-picture",
          "terrain --config rows.yaml --out artifacts/terrain/rows.h5 --no-picture",
          "train-expert --config expert.yaml --profile smoke --quiet"}) {
      const auto r = mtac::testing::RunMtac(dir, args);
      INFO(args << "\n" << r.err);
      REQUIRE(r.exit_code == 0);
    }
  }
  mtac::testing::RunResult Mpirun(int n, const std::string& args) const {
    return mtac::testing::RunMpirun(dir, n, args);
  }
};

}  // namespace

TEST_CASE("mpirun -np 2 and 3 evaluate writes the file one process writes", "[cli][mpi]") {
  if (!MTAC_HAVE_MPI) {
    WARN("built without MPI: nothing to test");
    return;
  }
  Folder f;
  const auto one = mtac::testing::RunMtac(
      f.dir, "evaluate --config sweep.yaml --out one.h5 --quiet --threads 1");
  REQUIRE(one.exit_code == 0);
  for (int n : {2, 3}) {
    const std::string out = "ranks" + std::to_string(n) + ".h5";
    const auto r =
        f.Mpirun(n, "evaluate --config sweep.yaml --out " + out + " --quiet --threads 1");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("6 trials on " + std::to_string(n) + " ranks") != std::string::npos);
    const mtac::h5::Reader a(f.dir / "one.h5"), b(f.dir / out);
    CHECK(a.GetStringAttribute("/", "fingerprint") == b.GetStringAttribute("/", "fingerprint"));
    CHECK(a.ReadStrings("/trials/outcome") == b.ReadStrings("/trials/outcome"));
    CHECK(a.ReadArray<double>("/trials/distance_m").data ==
          b.ReadArray<double>("/trials/distance_m").data);
    for (const char* name : {"/rollouts/p_GB_G", "/rollouts/joint_pos_rad", "/rollouts/command"})
      CHECK(a.ReadArray<float>(name).data == b.ReadArray<float>(name).data);
    // No shard files are left beside it.
    for (const auto& entry : fs::directory_iterator(f.dir.path()))
      CHECK(entry.path().filename().string().find(".rank") == std::string::npos);
    // A second run finds it up to date.
    const auto again =
        f.Mpirun(n, "evaluate --config sweep.yaml --out " + out + " --quiet --threads 1");
    CHECK(again.out.find("is up to date") != std::string::npos);
  }
}

TEST_CASE("under mpirun a failure is one error line on every rank's behalf, nothing written",
          "[cli][mpi]") {
  if (!MTAC_HAVE_MPI) {
    WARN("built without MPI: nothing to test");
    return;
  }
  Folder f;
  mtac::testing::WriteText(f.dir / "bad.yaml", "name: bad\nseed: -1\n");
  const auto r = f.Mpirun(2, "evaluate --config bad.yaml --out bad.h5 --quiet");
  CHECK(r.exit_code != 0);
  size_t lines = 0;
  for (size_t at = r.err.find("mtac: error:"); at != std::string::npos;
       at = r.err.find("mtac: error:", at + 1))
    ++lines;
  INFO(r.err);
  CHECK(lines == 1);
  CHECK(r.err.find("bad.yaml: seed: expected a non-negative integer") != std::string::npos);
  CHECK_FALSE(fs::exists(f.dir / "bad.h5"));
  const auto t = f.Mpirun(2, "terrain --config terrain.yaml --out t2.h5");
  CHECK(t.exit_code != 0);
  CHECK(t.err.find("only `mtac evaluate`, `mtac train-expert`, `mtac train-high` and `mtac bench "
                   "train` run under mpirun (got 'terrain')") != std::string::npos);
  CHECK_FALSE(fs::exists(f.dir / "t2.h5"));
}
