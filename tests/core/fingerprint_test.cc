// Fingerprints and the up-to-date check: what changes an artifact's identity and what does not,
// and in-place updates of a file through a copy.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <thread>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "core/sha256.h"
#include "core/up_to_date.h"
#include "test_util.h"

namespace mtac {
namespace {

ArtifactHeader Header() { return {"mtac.test", 1, "test", 1, "a: 1\n", 7, {}}; }

void WriteArtifact(const std::filesystem::path& path, const ArtifactHeader& header) {
  h5::Writer w(path);
  WriteProvenance(w, header);
  w.WriteScalar("/x", 1.0);
  w.Commit();
}

TEST_CASE("the fingerprint follows schema, stage version, identity config, seed and inputs") {
  const std::string base = ArtifactFingerprint(Header());
  CHECK(ArtifactFingerprint(Header()) == base);
  auto h = Header();
  h.stage_version = 2;
  CHECK(ArtifactFingerprint(h) != base);
  h = Header();
  h.seed = 8;
  CHECK(ArtifactFingerprint(h) != base);
  h = Header();
  h.config_yaml = "a: 2\n";
  CHECK(ArtifactFingerprint(h) != base);
  // An identity config replaces the full config: keys outside it (a budget) do not count.
  h.identity_yaml = "a: 1\n";
  CHECK(ArtifactFingerprint(h) == base);
  h = Header();
  h.schema = "mtac.other";
  CHECK(ArtifactFingerprint(h) != base);
}

TEST_CASE("an input is identified by its fingerprint, not by its bytes or time stamps") {
  testing::TempDir dir("fingerprint_inputs");
  WriteArtifact(dir / "in1.h5", Header());
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // another created_utc
  WriteArtifact(dir / "in2.h5", Header());
  CHECK(Sha256File(dir / "in1.h5") != Sha256File(dir / "in2.h5"));
  CHECK(InputFingerprint(dir / "in1.h5") == InputFingerprint(dir / "in2.h5"));
  CHECK(InputFingerprint(dir / "in1.h5") == ArtifactFingerprint(Header()));
  // Any other file is identified by its bytes.
  testing::WriteText(dir / "robot.urdf", "<robot/>");
  CHECK(InputFingerprint(dir / "robot.urdf") == Sha256Hex("<robot/>"));

  auto downstream = Header();
  downstream.inputs = {dir / "in1.h5"};
  const std::string a = ArtifactFingerprint(downstream);
  downstream.inputs = {dir / "in2.h5"};
  CHECK(ArtifactFingerprint(downstream) == a);
  auto other = Header();
  other.seed = 9;
  WriteArtifact(dir / "in2.h5", other);
  CHECK(ArtifactFingerprint(downstream) != a);
}

TEST_CASE("the up-to-date check: missing, stale, incomplete, up to date, unreadable") {
  testing::TempDir dir("fingerprint_fresh");
  const auto out = dir / "out.h5";
  CHECK(CheckFreshness(out, Header()).freshness == Freshness::kMissing);
  WriteArtifact(out, Header());
  CHECK(CheckFreshness(out, Header()).freshness == Freshness::kUpToDate);
  auto changed = Header();
  changed.config_yaml = "a: 3\n";
  CHECK(CheckFreshness(out, changed).freshness == Freshness::kStale);
  auto partial = Header();
  partial.complete = false;
  WriteArtifact(out, partial);
  CHECK(CheckFreshness(out, Header()).freshness == Freshness::kIncomplete);
  auto with_missing_input = Header();
  with_missing_input.inputs = {dir / "missing.h5"};
  CHECK(CheckFreshness(out, with_missing_input).freshness == Freshness::kStale);
  testing::WriteText(out, "not hdf5");
  const FreshnessCheck unreadable = CheckFreshness(out, Header());
  CHECK(unreadable.freshness == Freshness::kUnreadable);
  CHECK(unreadable.reason == out.string() + ": not an HDF5 file");
}

TEST_CASE("Writer in update mode changes a copy and renames it back on Commit") {
  testing::TempDir dir("writer_update");
  const auto path = dir / "a.h5";
  WriteArtifact(path, Header());
  {
    h5::Writer w(path, h5::Writer::Mode::kUpdate);
    w.SetAttribute("/", "seed", int64_t{99});
    // Not committed: the original stays as it was and no temporary file is left.
  }
  CHECK(h5::Reader(path).GetIntAttribute("/", "seed") == 7);
  CHECK_FALSE(std::filesystem::exists(dir / "a.h5.tmp"));
  {
    h5::Writer w(path, h5::Writer::Mode::kUpdate);
    w.SetAttribute("/", "seed", int64_t{99});
    w.Commit();
  }
  const h5::Reader r(path);
  CHECK(r.GetIntAttribute("/", "seed") == 99);
  CHECK(r.ReadScalar<double>("/x") == 1.0);  // everything else kept
}

}  // namespace
}  // namespace mtac

namespace mtac {
namespace {

TEST_CASE("a file made under other math libraries is stale and the reason says so") {
  testing::TempDir dir("fingerprint_math");
  auto made = Header();
  made.math_environment = "lapack liblapack.so.3.11.0 in /usr/lib/x86_64-linux-gnu/lapack\n";
  made.math_libraries = {"lapack /usr/lib/x86_64-linux-gnu/lapack/liblapack.so.3.11.0 abc"};
  WriteArtifact(dir / "a.h5", made);
  CHECK(CheckFreshness(dir / "a.h5", made).freshness == Freshness::kUpToDate);
  // The hashes are a record only: another build of the same library file name counts as equal.
  auto rebuilt = made;
  rebuilt.math_libraries = {"lapack /usr/lib/x86_64-linux-gnu/lapack/liblapack.so.3.11.0 def"};
  CHECK(CheckFreshness(dir / "a.h5", rebuilt).freshness == Freshness::kUpToDate);
  auto now = made;
  now.math_environment = "lapack liblapack.so.3 in /usr/lib/x86_64-linux-gnu/openblas-openmp\n";
  const FreshnessCheck other = CheckFreshness(dir / "a.h5", now);
  CHECK(other.freshness == Freshness::kStale);
  CHECK(other.reason ==
        "it was made under other math libraries (lapack liblapack.so.3.11.0 in "
        "/usr/lib/x86_64-linux-gnu/lapack; now lapack liblapack.so.3 in "
        "/usr/lib/x86_64-linux-gnu/openblas-openmp)");
  // A file from before the record.
  WriteArtifact(dir / "old.h5", Header());
  const FreshnessCheck old = CheckFreshness(dir / "old.h5", made);
  CHECK(old.freshness == Freshness::kStale);
  CHECK(old.reason == "it was made before mtac recorded its math libraries");
  // An independent reader sees both attributes.
  REQUIRE(std::system(
              ("h5dump -A " + (dir / "a.h5").string() + " > " + (dir / "dump").string()).c_str()) ==
          0);
  const std::string dump = testing::ReadText(dir / "dump");
  CHECK(dump.find("ATTRIBUTE \"math_environment\"") != std::string::npos);
  CHECK(dump.find("liblapack.so.3.11.0 abc") != std::string::npos);
}

}  // namespace
}  // namespace mtac
