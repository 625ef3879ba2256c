#pragma once
// Runs the real mtac binary for the CLI tests: its exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_util.h"

namespace mtac::testing {

struct RunResult {
  int exit_code = -1;  // -1 when killed by a signal (a crash)
  int signal = 0;      // the signal that killed it, else 0
  std::string out;
  std::string err;
};

// `mtac ARGS` run in `cwd`, its output captured in files under `scratch`.
inline RunResult RunMtac(const std::filesystem::path& cwd, const std::string& args,
                         const std::filesystem::path& scratch) {
  const std::string command = "cd '" + cwd.string() + "' && " + MTAC_BINARY + " " + args + " >'" +
                              (scratch / "stdout").string() + "' 2>'" +
                              (scratch / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // A shell reports a child killed by signal N as exit status 128 + N.
  if (r.exit_code > 128 && r.exit_code < 160) r.signal = r.exit_code - 128;
  r.out = ReadText(scratch / "stdout");
  r.err = ReadText(scratch / "stderr");
  return r;
}

inline RunResult RunMtac(const TempDir& dir, const std::string& args) {
  return RunMtac(dir.path(), args, dir.path());
}

inline size_t Lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace mtac::testing
