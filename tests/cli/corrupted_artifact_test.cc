// Damaged artifacts through the real binary. For every reader (terrain, policy, high-level policy,
// training checkpoint on resume, evaluation) each damage is refused with exit code 1 and one line
// naming the file: a truncated file, one flipped bit in a dataset (caught by its Fletcher-32
// checksum), a NaN weight, a wrong schema, and `complete = 0` (an unfinished run). The damage is
// done with the HDF5 C API directly, not with mtac's writer.

#include <hdf5.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using mtac::testing::RunResult;

// A tiny pipeline: terrain, rows, two experts, a high-level policy over them, an evaluation.
struct Pipeline {
  mtac::testing::TempDir dir{"cli_corrupted"};
  RunResult Run(const std::string& args) const { return mtac::testing::RunMtac(dir, args); }
  void MustRun(const std::string& args) const {
    const RunResult r = Run(args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
  }
  Pipeline() {
    mtac::testing::WriteTinyTerrainConfigs(dir.path());
    for (const char* name : {"a", "b"})
      mtac::testing::WriteText(
          dir / (std::string(name) + ".yaml"),
          "name: " + std::string(name) + "\nenv: {terrain: {file: artifacts/terrain/t.h5}}\n");
    mtac::testing::WriteTinySweep(dir / "sweep.yaml", "artifacts/policies/a.h5",
                                  "{time_budget_factor: 0.05}");
    MustRun("terrain --config terrain.yaml --out artifacts/terrain/t.h5 --no-picture");
    MustRun("terrain --config rows.yaml --out artifacts/terrain/rows.h5 --no-picture");
    for (const char* name : {"a", "b"})
      MustRun(std::string("train-expert --quiet --profile smoke --config ") + name + ".yaml");
    MustRun(HighLevel("artifacts/policies/hl.h5"));
    MustRun("evaluate --quiet --config sweep.yaml --out artifacts/eval/tiny.h5");
  }
  static std::string HighLevel(const std::string& out) {
    return "train-high --quiet --config configs/high_level.yaml --profile smoke "
           "--set 'experts=[artifacts/policies/a.h5, artifacts/policies/b.h5]' "
           "--set 'episodes.terrain_files=[artifacts/terrain/t.h5]' --out " +
           out;
  }
};

// --- damage, with the HDF5 C API ---

void Truncate(const fs::path& file) { fs::resize_file(file, fs::file_size(file) / 2); }

// Flips one bit in the middle of the stored bytes of `dataset` (its single chunk).
void FlipBit(const fs::path& file, const std::string& dataset) {
  haddr_t address = HADDR_UNDEF;
  hsize_t size = 0;
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t offset[8] = {};
    unsigned mask = 0;
    REQUIRE(H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &size) >= 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  REQUIRE(size > 0);
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  const auto at = static_cast<std::streamoff>(address + size / 2);
  io.seekg(at);
  char byte = 0;
  io.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x10);
  io.seekp(at);
  io.write(&byte, 1);
}

constexpr char kChecksumMessage[] = "checksum mismatch: the file is corrupted";

// Flips one bit of the resolved config text stored in the root attribute config_yaml (found by
// its key "seed: ", which every config has and no dataset holds).
void FlipConfigBit(const fs::path& file) {
  std::string bytes = mtac::testing::ReadText(file);
  const size_t at = bytes.find("seed: ");
  REQUIRE(at != std::string::npos);
  bytes[at + 2] = static_cast<char>(bytes[at + 2] ^ 0x01);
  std::ofstream(file, std::ios::binary) << bytes;
}

// Rewrites element 0 of a float dataset as NaN (HDF5 recomputes the checksum: only mtac's own
// check of the values can catch it).
void WriteNan(const fs::path& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<float> values(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  REQUIRE(H5Dread(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  values[0] = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

void SetRootAttribute(const fs::path& file, const char* name, const std::string& text) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Adelete(f, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(H5Awrite(a, type, text.c_str()) >= 0);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}

void SetIncomplete(const fs::path& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t a = H5Aopen(f, "complete", H5P_DEFAULT);
  const int64_t zero = 0;
  REQUIRE(H5Awrite(a, H5T_NATIVE_INT64, &zero) >= 0);
  H5Aclose(a);
  H5Fclose(f);
}

struct Damage {
  std::string name;
  std::function<void(const fs::path&)> apply;
  std::string expected;  // in the message, after the file name
};

// The damages of one artifact: `dataset` is flipped, `weight` (if any) set to NaN.
std::vector<Damage> Damages(const std::string& dataset, const std::string& weight) {
  std::vector<Damage> damages = {
      {"truncated", Truncate, "cannot open HDF5 file"},
      {"a flipped bit in the root attribute config_yaml", FlipConfigBit, kChecksumMessage},
      {"a flipped bit in " + dataset, [=](const fs::path& f) { FlipBit(f, dataset); },
       kChecksumMessage},
      {"a wrong schema", [](const fs::path& f) { SetRootAttribute(f, "schema", "mtac.bogus"); },
       "'mtac.bogus'"},
      {"complete = 0", SetIncomplete, "an unfinished run (complete = 0"},
  };
  if (!weight.empty())
    damages.push_back({"a NaN in " + weight, [=](const fs::path& f) { WriteNan(f, weight); },
                       weight + "[0] is nan"});
  return damages;
}

// Each damage, applied to a fresh copy of `file`, makes `command` fail with one line naming
// `file`; the original is restored after each.
void CheckRefused(const Pipeline& p, const std::string& file, const std::vector<Damage>& damages,
                  const std::string& command, const std::string& shown_as) {
  const fs::path path = p.dir / file, good = p.dir / (file + ".good");
  fs::copy_file(path, good);
  for (const Damage& damage : damages) {
    damage.apply(path);
    const RunResult r = p.Run(command);
    INFO(command << "\n" << damage.name << "\nstderr: " << r.err << "stdout: " << r.out);
    CHECK(r.exit_code == 1);
    CHECK(mtac::testing::Lines(r.err) == 1);
    CHECK(r.err.find(shown_as + ": ") != std::string::npos);
    CHECK(r.err.find(damage.expected) != std::string::npos);
    fs::copy_file(good, path, fs::copy_options::overwrite_existing);
  }
  fs::remove(good);
}

const char* kWeight = "/actor/layer_0/weight";

}  // namespace

TEST_CASE("every reader refuses a damaged artifact with one line naming the file",
          "[cli][integrity]") {
  Pipeline p;
  SECTION("terrain, read by train-expert and evaluate") {
    const auto damages = Damages("/height_m", "");
    CheckRefused(p, "artifacts/terrain/t.h5", damages,
                 "train-expert --quiet --profile smoke --config a.yaml --out fresh.h5",
                 "artifacts/terrain/t.h5");
    CheckRefused(p, "artifacts/terrain/rows.h5", damages,
                 "evaluate --quiet --config sweep.yaml --out fresh_eval.h5",
                 "artifacts/terrain/rows.h5");
  }
  SECTION("policy, read by play, evaluate and train-high") {
    const auto damages = Damages(kWeight, kWeight);
    CheckRefused(p, "artifacts/policies/a.h5", damages,
                 "play --policy artifacts/policies/a.h5 --terrain plane --duration 0.1 --out r.h5",
                 "artifacts/policies/a.h5");
    CheckRefused(p, "artifacts/policies/a.h5", damages,
                 "evaluate --quiet --config sweep.yaml --out fresh_eval.h5",
                 "artifacts/policies/a.h5");
    CheckRefused(p, "artifacts/policies/a.h5", damages, Pipeline::HighLevel("fresh_hl.h5"),
                 "artifacts/policies/a.h5");
  }
  SECTION("high-level policy, read by play") {
    CheckRefused(p, "artifacts/policies/hl.h5", Damages(kWeight, kWeight),
                 "play --policy artifacts/policies/hl.h5 --terrain plane --duration 0.1 --out r.h5",
                 "artifacts/policies/hl.h5");
  }
  SECTION("training checkpoint, read on resume") {
    // Extending the budget resumes the finished run; complete = 0 is then an ordinary unfinished
    // run to resume, so it is not a damage here.
    auto damages = Damages("/optimizer/exp_avg/actor/layer_0/weight",
                           "/optimizer/exp_avg_sq/actor/layer_0/weight");
    damages.erase(damages.begin() + 4);
    damages[0].expected = "cannot be read";
    CheckRefused(p, "artifacts/policies/b.h5", damages,
                 "train-expert --quiet --profile smoke --config b.yaml "
                 "--set train.max_iterations=3",
                 "artifacts/policies/b.h5");
  }
  SECTION("evaluation, read by report") {
    auto damages = Damages("/trials/distance_m", "");
    CheckRefused(p, "artifacts/eval/tiny.h5", damages,
                 "report --in artifacts/eval/tiny.h5 --out fresh_report", "artifacts/eval/tiny.h5");
    CHECK_FALSE(fs::exists(p.dir / "fresh_report"));
  }
}

TEST_CASE("an input changed since an artifact was made is named", "[cli][integrity]") {
  Pipeline p;
  // Retrain expert b (another seed): the high-level policy was trained over the old one.
  p.MustRun("train-expert --quiet --profile smoke --config b.yaml --set seed=7");
  const RunResult r =
      p.Run("play --policy artifacts/policies/hl.h5 --terrain plane --duration 0.1 --out r.h5");
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(mtac::testing::Lines(r.err) == 1);
  CHECK(r.err.find("artifacts/policies/hl.h5: its input artifacts/policies/b.h5 has changed") !=
        std::string::npos);
  // The evaluation was made with policy a; retrain it and the report refuses the stale trials.
  p.MustRun("train-expert --quiet --profile smoke --config a.yaml --set seed=8");
  const RunResult report = p.Run("report --in artifacts/eval/tiny.h5 --out fresh_report");
  INFO(report.err);
  CHECK(report.exit_code == 1);
  CHECK(report.err.find("artifacts/eval/tiny.h5: its input artifacts/policies/a.h5 has changed") !=
        std::string::npos);
}
