// Two mtac processes writing one output: the second fails at once with one line naming the output
// and the first one's pid, and the first finishes undisturbed.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "cli/cli_run.h"
#include "core/hdf5_file.h"
#include "test_util.h"

TEST_CASE("a second writer of the same output fails at once", "[cli][lock]") {
  namespace fs = std::filesystem;
  mtac::testing::TempDir dir("cli_two_writers");
  fs::create_directory_symlink(fs::path(MTAC_SOURCE_DIR) / "configs", dir / "configs");
  mtac::testing::WriteText(dir / "expert.yaml", "name: tiny\nenv: {terrain: {file: plane}}\n");
  const std::string train =
      "train-expert --quiet --profile smoke --config expert.yaml --out p.h5 "
      "--set train.max_iterations=100000";
  // The first writer, in the background (exec: its pid is the shell's).
  const pid_t first = ::fork();
  REQUIRE(first >= 0);
  // However the test ends, the background run does not outlive it.
  struct Reaper {
    pid_t pid;
    bool reaped = false;
    ~Reaper() {
      if (reaped) return;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  } reaper{first};
  if (first == 0) {
    const std::string command = "cd '" + dir.path().string() + "' && exec " + MTAC_BINARY + " " +
                                train + " >first.out 2>first.err";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "p.h5") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  REQUIRE(fs::exists(dir / "p.h5.lock"));

  // (One iteration: were the lock broken, the test would not hang on a second long run.)
  const auto second =
      mtac::testing::RunMtac(dir.path(), train + " --set train.max_iterations=1", dir.path());
  CHECK(second.exit_code == 1);
  CHECK(second.err == "mtac: error: p.h5: another mtac process (pid " + std::to_string(first) +
                          ") is writing it (lock p.h5.lock); wait for it to finish or stop it\n");
  // So do the other stages that write, here play onto the same file.
  const auto play = mtac::testing::RunMtac(
      dir.path(), "play --policy p.h5 --terrain plane --duration 0.1 --out p.h5", dir.path());
  CHECK(play.exit_code == 1);
  CHECK(play.err.find("another mtac process") != std::string::npos);

  // The first stops cleanly on SIGTERM, its checkpoint whole.
  ::kill(first, SIGTERM);
  int status = 0;
  REQUIRE(::waitpid(first, &status, 0) == first);
  reaper.reaped = true;
  INFO(mtac::testing::ReadText(dir / "first.err"));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);  // stopped, resumable
  CHECK(mtac::h5::Reader(dir / "p.h5").GetStringAttribute("/", "schema") == "mtac.policy");
  CHECK_FALSE(fs::exists(dir / "p.h5.lock"));
}
