// The advisory lock on an output: a second holder fails at once with a message naming the output
// and the holder's pid; the lock file goes when the lock is released; a stale, unlocked lock file
// (a killed run's) is taken over.

#include <unistd.h>

#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "core/error.h"
#include "core/output_lock.h"
#include "test_util.h"

TEST_CASE("an output is locked by one writer at a time") {
  mtac::testing::TempDir dir("output_lock");
  const auto out = dir / "sub" / "policy.h5";
  const auto lock_file = dir / "sub" / "policy.h5.lock";
  {
    const mtac::OutputLock first(out);
    CHECK(std::filesystem::exists(lock_file));
    CHECK(mtac::testing::ReadText(lock_file) == std::to_string(::getpid()));
    try {
      const mtac::OutputLock second(out);
      FAIL("a second lock was granted");
    } catch (const mtac::Error& e) {
      CHECK(std::string(e.what()) == out.string() + ": another mtac process (pid " +
                                         std::to_string(::getpid()) + ") is writing it (lock " +
                                         lock_file.string() +
                                         "); wait for it to finish or stop it");
    }
  }
  CHECK_FALSE(std::filesystem::exists(lock_file));
  // A killed run leaves an unlocked lock file behind: the next writer takes it over.
  mtac::testing::WriteText(lock_file, "12345");
  std::optional<mtac::OutputLock> again;
  CHECK_NOTHROW(again.emplace(out));
  again.reset();
  CHECK_FALSE(std::filesystem::exists(lock_file));
  // A report folder, given with or without its trailing slash, locks as FOLDER.lock.
  const mtac::OutputLock folder(dir / "report" / "");
  CHECK(std::filesystem::exists(dir / "report.lock"));
  CHECK_THROWS_AS(mtac::OutputLock(dir / "report"), mtac::Error);
}
