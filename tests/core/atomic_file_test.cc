// Atomic file writing: the final name only ever names a complete file, and a failure leaves the
// previous file as it was with no temporary behind.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "test_util.h"

TEST_CASE("WriteFileAtomic creates the folder, replaces the file and leaves no temporary") {
  mtac::testing::TempDir dir("atomic_file");
  const auto path = dir / "sub" / "table.md";
  mtac::WriteFileAtomic(path, "hello\n");
  CHECK(mtac::testing::ReadText(path) == "hello\n");
  CHECK_FALSE(std::filesystem::exists(mtac::TemporaryPathFor(path)));
  mtac::WriteFileAtomic(path, "again\n");
  CHECK(mtac::testing::ReadText(path) == "again\n");
  CHECK(mtac::TemporaryPathFor(path) == dir / "sub" / "table.md.tmp");
}

TEST_CASE("a failed commit leaves the old file and removes the temporary") {
  mtac::testing::TempDir dir("atomic_file_fail");
  // The target is a non-empty folder: rename(2) cannot replace it.
  const auto target = dir / "target";
  std::filesystem::create_directories(target / "inside");
  const auto temp = mtac::TemporaryPathFor(target);
  { std::ofstream(temp) << "new"; }
  CHECK_THROWS_AS(mtac::CommitTemporary(temp, target), mtac::Error);
  CHECK(std::filesystem::is_directory(target / "inside"));
  CHECK_FALSE(std::filesystem::exists(temp));
}

TEST_CASE("a folder that cannot be created is an error naming the file") {
  mtac::testing::TempDir dir("atomic_file_folder");
  { std::ofstream(dir / "plain") << "x"; }
  const auto path = dir / "plain" / "file.txt";  // its folder would be inside a regular file
  try {
    mtac::WriteFileAtomic(path, "text");
    FAIL("no error");
  } catch (const mtac::Error& e) {
    CHECK(std::string(e.what()).find(path.string()) != std::string::npos);
  }
  CHECK(mtac::testing::ReadText(dir / "plain") == "x");
}
