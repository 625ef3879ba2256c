#include "core/hdf5_file.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "core/provenance.h"
#include "core/sha256.h"
#include "test_util.h"

using mtac::h5::Reader;
using mtac::h5::Writer;

TEST_CASE("Every dataset and attribute type round-trips", "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_roundtrip");
  const auto path = dir / "a.h5";
  const std::vector<float> f = {1.5f, -2.25f, 3.0f, 4.0f, 5.0f, 6.0f};
  const std::vector<int64_t> i64 = {-1, 0, 1LL << 40};
  const std::vector<uint64_t> u64 = {0, ~0ull};
  {
    Writer w(path);
    w.WriteArray("/group/sub/floats", f.data(), {2, 3});
    w.WriteArray("/doubles", std::vector<double>{0.1, 0.2});
    w.WriteArray("/i32", std::vector<int32_t>{-7, 7});
    w.WriteArray("/i64", i64);
    w.WriteArray("/u8", std::vector<uint8_t>{0, 255});
    w.WriteArray("/u64", u64);
    w.WriteArray("/empty", std::vector<double>{});
    w.WriteScalar("/scalar", 2.5);
    w.WriteStrings("/names", {"alpha", "", "gamma delta"});
    w.WriteString("/text", "hello");
    w.SetAttribute("/", "s", "root string");
    w.SetAttribute("/doubles", "units", "m");
    w.SetAttribute("/", "d", 0.125);
    w.SetAttribute("/", "i", int64_t{-42});
    w.SetAttribute("/", "ss", std::vector<std::string>{"x", "y"});
    w.SetAttribute("/", "dd", std::vector<double>{1.0, 2.0, 3.0});
    w.SetAttribute("/", "none", std::vector<std::string>{});
    w.Commit();
  }
  REQUIRE_FALSE(std::filesystem::exists(dir / "a.h5.tmp"));
  Reader r(path);
  const auto floats = r.ReadArray<float>("/group/sub/floats");
  CHECK(floats.data == f);
  CHECK(floats.dims == std::vector<hsize_t>{2, 3});
  CHECK(r.ReadArray<double>("/doubles").data == std::vector<double>{0.1, 0.2});
  CHECK(r.ReadArray<int32_t>("/i32").data == std::vector<int32_t>{-7, 7});
  CHECK(r.ReadArray<int64_t>("/i64").data == i64);
  CHECK(r.ReadArray<uint8_t>("/u8").data == std::vector<uint8_t>{0, 255});
  CHECK(r.ReadArray<uint64_t>("/u64").data == u64);
  CHECK(r.ReadArray<double>("/empty").data.empty());
  CHECK(r.ReadScalar<double>("/scalar") == 2.5);
  CHECK(r.ReadStrings("/names") == std::vector<std::string>{"alpha", "", "gamma delta"});
  CHECK(r.ReadString("/text") == "hello");
  CHECK(r.GetStringAttribute("/", "s") == "root string");
  CHECK(r.GetStringAttribute("/doubles", "units") == "m");
  CHECK(r.GetDoubleAttribute("/", "d") == 0.125);
  CHECK(r.GetIntAttribute("/", "i") == -42);
  CHECK(r.GetStringsAttribute("/", "ss") == std::vector<std::string>{"x", "y"});
  CHECK(r.GetDoublesAttribute("/", "dd") == std::vector<double>{1.0, 2.0, 3.0});
  CHECK(r.GetStringsAttribute("/", "none").empty());
  CHECK(r.Has("/group/sub/floats"));
  CHECK_FALSE(r.Has("/group/missing/floats"));
  CHECK_THROWS_WITH(r.ReadArray<float>("/nope"), Catch::EndsWith("a.h5: missing dataset /nope"));
  CHECK_THROWS_WITH(r.GetIntAttribute("/", "s"),
                    Catch::EndsWith("attribute /@s is not an integer"));
}

TEST_CASE("An uncommitted writer leaves the previous file untouched and no temp file",
          "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_atomic");
  const auto path = dir / "out.h5";
  mtac::testing::WriteText(path, "previous content");
  try {
    Writer w(path);
    w.WriteScalar("/x", 1.0);
    throw mtac::Error("simulated failure mid-write");
  } catch (const mtac::Error&) {
  }
  CHECK(mtac::testing::ReadText(path) == "previous content");
  CHECK_FALSE(std::filesystem::exists(dir / "out.h5.tmp"));
}

TEST_CASE("A stale PATH.tmp of a killed run is overwritten, and the new file is checksummed",
          "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_stale_tmp");
  const auto path = dir / "out.h5";
  mtac::testing::WriteText(dir / "out.h5.tmp", std::string(100000, 'x'));
  {
    Writer w(path);
    w.WriteArray("/weights", std::vector<float>{1.0f, 2.0f, 3.0f});
    w.WriteScalar("/step", int64_t{7});
    w.WriteStrings("/names", {"a", "bc"});
    w.SetAttribute("/", "note", "text");
    w.Commit();
  }
  CHECK_FALSE(std::filesystem::exists(dir / "out.h5.tmp"));
  const Reader r(path);
  CHECK(r.ReadArray<float>("/weights").data == std::vector<float>{1.0f, 2.0f, 3.0f});
  CHECK(r.ReadStrings("/names") == std::vector<std::string>{"a", "bc"});
  CHECK(r.GetStringAttribute("/", "note") == "text");
  // Arrays carry the Fletcher-32 filter, scalars are compact (in the checksummed object header).
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t weights = H5Dopen2(file, "/weights", H5P_DEFAULT);
  const hid_t weights_dcpl = H5Dget_create_plist(weights);
  bool fletcher = false;
  for (int k = 0; k < H5Pget_nfilters(weights_dcpl); ++k) {
    unsigned flags = 0;
    size_t n = 0;
    fletcher |= H5Pget_filter2(weights_dcpl, static_cast<unsigned>(k), &flags, &n, nullptr, 0,
                               nullptr, nullptr) == H5Z_FILTER_FLETCHER32;
  }
  CHECK(fletcher);
  const hid_t step = H5Dopen2(file, "/step", H5P_DEFAULT);
  const hid_t step_dcpl = H5Dget_create_plist(step);
  CHECK(H5Pget_layout(step_dcpl) == H5D_COMPACT);
  for (hid_t id : {step_dcpl, weights_dcpl}) H5Pclose(id);
  for (hid_t id : {step, weights}) H5Dclose(id);
  H5Fclose(file);
}

TEST_CASE("Provenance round-trips and records input hashes", "[core][hdf5][provenance]") {
  mtac::testing::TempDir dir("hdf5_provenance");
  mtac::testing::WriteText(dir / "input.bin", "input bytes");
  const auto path = dir / "art.h5";
  {
    Writer w(path);
    mtac::WriteProvenance(w, {"mtac.test", 2, "test", 3, "seed: 5\n", 5, {dir / "input.bin"}});
    w.Commit();
  }
  const Reader r = Reader::OpenArtifact(path, "mtac.test", 2);
  const mtac::Provenance p = mtac::ReadProvenance(r);
  CHECK(p.schema == "mtac.test");
  CHECK(p.schema_version == 2);
  CHECK(p.stage == "test");
  CHECK(p.stage_version == 3);
  CHECK(p.config_yaml == "seed: 5\n");
  CHECK(p.seed == 5);
  CHECK(p.git_commit.size() >= 7);
  CHECK(p.created_utc.size() == 20);
  REQUIRE(p.input_paths.size() == 1);
  CHECK(p.input_sha256[0] == mtac::Sha256Hex("input bytes"));
}

TEST_CASE("Readers reject wrong schemas, newer versions, truncated and non-HDF5 files",
          "[core][hdf5]") {
  mtac::testing::TempDir dir("hdf5_reject");
  const auto path = dir / "art.h5";
  {
    Writer w(path);
    mtac::WriteProvenance(w, {"mtac.policy", 3, "train-expert", 1, "", 0, {}});
    std::vector<float> big(100000, 1.0f);
    w.WriteArray("/big", big);
    w.Commit();
  }
  CHECK_THROWS_WITH(Reader::OpenArtifact(path, "mtac.terrain", 1),
                    path.string() + ": schema is 'mtac.policy', expected 'mtac.terrain'");
  CHECK_THROWS_WITH(Reader::OpenArtifact(path, "mtac.policy", 2),
                    Catch::Contains("schema_version 3 of 'mtac.policy' is not supported"));
  // Truncate to half its size.
  const auto truncated = dir / "truncated.h5";
  std::filesystem::copy_file(path, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(path) / 2);
  CHECK_THROWS_WITH(Reader::OpenArtifact(truncated, "mtac.policy", 3),
                    Catch::StartsWith(truncated.string() + ": "));
  mtac::testing::WriteText(dir / "text.h5", "not hdf5");
  CHECK_THROWS_WITH(Reader(dir / "text.h5"), (dir / "text.h5").string() + ": not an HDF5 file");
  CHECK_THROWS_WITH(Reader(dir / "none.h5"), (dir / "none.h5").string() + ": file not found");
}
