// `mpirun -np N mtac train-expert` and `train-high` (docs/cluster.md, rl/ppo.h) through the real
// binary and OpenMPI's mpirun: 2 and 3 ranks write the policy file and log one process writes with
// the same shards (every dataset, compared by h5diff, an independent reader; only the timing
// columns of the log differ; the same fingerprint and config), a checkpoint of 2 ranks resumes on 1
// process and one of 1 process on 3 ranks, and a failing or mismatched rank ends every rank with
// one error line and leaves no file. Skipped when mtac was built without MPI.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "cli/cli_run.h"
#include "core/hdf5_file.h"
#include "csv_reader.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;

// The log columns that time the run: they differ between any two runs.
const char* const kTimingColumns[] = {"collection_time_s", "learning_time_s", "steps_per_s",
                                      "wall_time_s"};

struct Folder {
  mtac::testing::TempDir dir{"cli_mpi_train"};
  Folder() {
    mtac::testing::WriteTinyTerrainConfigs(dir.path());
    mtac::testing::WriteText(dir / "expert.yaml",
                             "name: tiny\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
    const auto r = mtac::testing::RunMtac(
        dir, "terrain --config terrain.yaml --out artifacts/terrain/t.h5 --no-picture");
    REQUIRE(r.exit_code == 0);
  }
  // train-expert's arguments: the smoke profile with `shards` work shards, into `out`.
  static std::string Train(const std::string& out, int shards, const std::string& more = "") {
    return "train-expert --config expert.yaml --profile smoke --quiet --threads 1 --out " + out +
           " --set ppo.num_work_shards=" + std::to_string(shards) + more;
  }
  void MustRun(const std::string& args) const {
    const auto r = mtac::testing::RunMtac(dir, args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  }
  void MustMpirun(int n, const std::string& args) const {
    const auto r = mtac::testing::RunMpirun(dir, n, args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  }
  // h5diff's verdict on two files: "" when every dataset is equal but the timing columns of the
  // log, else its report. The root's attributes (provenance, with the time of writing) are not
  // compared here.
  std::string Differences(const std::string& a, const std::string& b) const {
    std::string excluded = " --exclude-attribute /";
    for (const char* c : kTimingColumns) excluded += std::string(" --exclude-path /log/") + c;
    const auto r =
        mtac::testing::RunCaptured(dir.path(), "h5diff" + excluded + " " + a + " " + b, dir.path());
    return r.exit_code == 0 ? "" : r.out + r.err;
  }
  // The CSV logs equal but for the timing columns.
  void CheckSameCsv(const std::string& a, const std::string& b) const {
    const auto x = mtac::testing::ReadCsvRecords(mtac::testing::ReadText(dir / a));
    const auto y = mtac::testing::ReadCsvRecords(mtac::testing::ReadText(dir / b));
    REQUIRE(x.size() >= 2);  // a header and rows
    REQUIRE(x.size() == y.size());
    REQUIRE(x[0] == y[0]);
    for (size_t c = 0; c < x[0].size(); ++c) {
      bool timing = false;
      for (const char* t : kTimingColumns) timing |= x[0][c] == t;
      if (timing) continue;
      for (size_t r = 1; r < x.size(); ++r) {
        INFO(x[0][c] << " row " << r);
        CHECK(x[r][c] == y[r][c]);
      }
    }
  }
};

bool HaveMpi() {
  if (!MTAC_HAVE_MPI) WARN("built without MPI: nothing to test");
  return MTAC_HAVE_MPI;
}

}  // namespace

TEST_CASE("mpirun -np 2 and 3 train-expert writes what one process with the same shards writes",
          "[cli][mpi]") {
  if (!HaveMpi()) return;
  Folder f;
  for (const auto& [ranks, shards] : {std::pair{2, 4}, std::pair{3, 3}}) {
    const std::string one = "one" + std::to_string(shards) + ".h5";
    const std::string many = "ranks" + std::to_string(ranks) + ".h5";
    f.MustRun(Folder::Train(one, shards));
    f.MustMpirun(ranks, Folder::Train(many, shards));
    INFO(ranks << " ranks, " << shards << " shards");
    CHECK(f.Differences(one, many).empty());
    const mtac::h5::Reader a(f.dir / one), b(f.dir / many);
    for (const char* attribute : {"fingerprint", "config_yaml", "config_overrides"})
      CHECK(a.GetStringAttribute("/", attribute) == b.GetStringAttribute("/", attribute));
    f.CheckSameCsv("one" + std::to_string(shards) + "_log.csv",
                   "ranks" + std::to_string(ranks) + "_log.csv");
    // Not a test that cannot fail: another shard count is another run.
    if (shards == 4) {
      f.MustRun(Folder::Train("other.h5", 2));
      CHECK_FALSE(f.Differences(one, "other.h5").empty());
    }
  }
  // The ranks' block states went through the temporary folder; none is left there.
  const auto listed = mtac::testing::RunCaptured(
      f.dir.path(), "ls ${TMPDIR:-/tmp} | grep -c '^mtac_env_block' || true", f.dir.path());
  CHECK(listed.out == "0\n");
}

// Resumed runs end where the uninterrupted one ends, log included (its episode window is in the
// checkpoint since 2026-12-18).
TEST_CASE("a checkpoint of 2 ranks resumes on one process, and one of one process on 3 ranks",
          "[cli][mpi]") {
  if (!HaveMpi()) return;
  Folder f;
  const std::string one_iteration = " --set train.max_iterations=1";
  f.MustRun(Folder::Train("whole.h5", 6));
  SECTION("2 ranks, then 1 process") {
    f.MustMpirun(2, Folder::Train("a.h5", 6, one_iteration));
    f.MustRun(Folder::Train("a.h5", 6, " --resume"));
    CHECK(f.Differences("whole.h5", "a.h5").empty());
  }
  SECTION("1 process, then 3 ranks") {
    f.MustRun(Folder::Train("b.h5", 6, one_iteration));
    f.MustMpirun(3, Folder::Train("b.h5", 6, " --resume"));
    CHECK(f.Differences("whole.h5", "b.h5").empty());
  }
}

TEST_CASE("mpirun train-high writes what one process writes and resumes on other rank counts",
          "[cli][mpi]") {
  if (!HaveMpi()) return;
  Folder f;
  mtac::testing::WriteText(f.dir / "b.yaml",
                           "name: b\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
  f.MustRun(Folder::Train("artifacts/policies/a.h5", 2));
  f.MustRun("train-expert --config b.yaml --profile smoke --quiet --threads 1 --set seed=7");
  // 2 groups of 4 robots: with 3 shards the ranks hold robots [0, 2), [2, 5), [5, 8).
  const auto high = [](const std::string& out, const std::string& more) {
    return "train-high --quiet --config configs/high_level.yaml --profile smoke --threads 1 "
           "--set 'experts=[artifacts/policies/a.h5, artifacts/policies/b.h5]' "
           "--set 'episodes.terrain_files=[artifacts/terrain/t.h5, plane]' "
           "--set ppo.num_work_shards=3 --out " +
           out + more;
  };
  for (const std::string observation : {"paper", "paper_history"}) {
    INFO("controller.observation: " << observation);
    const std::string o = " --set controller.observation=" + observation;
    f.MustRun(high("one.h5", o));
    for (int ranks : {2, 3}) {
      const std::string many = "ranks" + std::to_string(ranks) + ".h5";
      f.MustMpirun(ranks, high(many, o));
      INFO(ranks << " ranks");
      CHECK(f.Differences("one.h5", many).empty());
      f.CheckSameCsv("one_log.csv", "ranks" + std::to_string(ranks) + "_log.csv");
    }
    // Interrupted after iteration 1 on 3 ranks, resumed on one process, and the reverse.
    const std::string first = o + " --set train.max_iterations=1", resume = o + " --resume";
    f.MustMpirun(3, high("a.h5", first));
    f.MustRun(high("a.h5", resume));
    CHECK(f.Differences("one.h5", "a.h5").empty());
    f.MustRun(high("b.h5", first));
    f.MustMpirun(2, high("b.h5", resume));
    CHECK(f.Differences("one.h5", "b.h5").empty());
  }
}

TEST_CASE("under mpirun a failing or mismatched rank stops every rank with one error line",
          "[cli][mpi]") {
  if (!HaveMpi()) return;
  Folder f;
  const auto one_error_line = [](const mtac::testing::RunResult& r) {
    size_t lines = 0;
    for (size_t at = r.err.find("mtac: error:"); at != std::string::npos;
         at = r.err.find("mtac: error:", at + 1))
      ++lines;
    return lines == 1;
  };
  // Rank 1 alone gets a bad value (mpirun's MPMD form: a second program line).
  const std::string rank1 = std::string(" : -np 1 ") + MTAC_BINARY + " ";
  SECTION("a bad config on rank 1") {
    const auto r = mtac::testing::RunMpirun(f.dir, 1, Folder::Train("bad.h5", 2),
                                            rank1 + Folder::Train("bad.h5", 2, " --set seed=-1"));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(one_error_line(r));
    CHECK(r.err.find("seed: expected a non-negative integer") != std::string::npos);
    CHECK(r.err.find("(rank 1)") != std::string::npos);
  }
  SECTION("a terrain file missing where rank 1 runs") {
    // Rank 1 runs the same command in a folder of its own that has no terrain (as a node
    // without the shared file system would).
    const fs::path elsewhere = f.dir / "elsewhere";
    fs::create_directory(elsewhere);
    fs::create_directory_symlink(fs::path(MTAC_SOURCE_DIR) / "configs", elsewhere / "configs");
    fs::copy_file(f.dir / "expert.yaml", elsewhere / "expert.yaml");
    const auto r = mtac::testing::RunMpirun(f.dir, 1, Folder::Train("bad.h5", 2),
                                            " : -np 1 -wdir '" + elsewhere.string() + "' " +
                                                MTAC_BINARY + " " + Folder::Train("bad.h5", 2));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(one_error_line(r));
    CHECK(r.err.find("artifacts/terrain/t.h5") != std::string::npos);
    CHECK(r.err.find("(rank 1)") != std::string::npos);
    CHECK_FALSE(fs::exists(elsewhere / "bad.h5"));
  }
  SECTION("two valid configs that differ") {
    const auto r = mtac::testing::RunMpirun(f.dir, 1, Folder::Train("bad.h5", 2),
                                            rank1 + Folder::Train("bad.h5", 2, " --set seed=5"));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(one_error_line(r));
    CHECK(r.err.find("rank 1 was given another run than rank 0") != std::string::npos);
  }
  SECTION("more ranks than work shards") {
    const auto r = mtac::testing::RunMpirun(f.dir, 3, Folder::Train("bad.h5", 2));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(one_error_line(r));
    CHECK(r.err.find("ppo.num_work_shards = 2 is smaller than the 3 ranks") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(f.dir / "bad.h5"));
  CHECK_FALSE(fs::exists(f.dir / "bad_log.csv"));
}
