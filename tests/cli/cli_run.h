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

// The shell command `command` run in `cwd`, its output captured in files under `scratch`.
inline RunResult RunCaptured(const std::filesystem::path& cwd, const std::string& command,
                             const std::filesystem::path& scratch) {
  const std::string line = "cd '" + cwd.string() + "' && (" + command + ") >'" +
                           (scratch / "stdout").string() + "' 2>'" + (scratch / "stderr").string() +
                           "'";
  const int status = std::system(line.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // A shell reports a child killed by signal N as exit status 128 + N.
  if (r.exit_code > 128 && r.exit_code < 160) r.signal = r.exit_code - 128;
  r.out = ReadText(scratch / "stdout");
  r.err = ReadText(scratch / "stderr");
  return r;
}

// `mtac ARGS` run in `cwd`, its output captured in files under `scratch`.
inline RunResult RunMtac(const std::filesystem::path& cwd, const std::string& args,
                         const std::filesystem::path& scratch) {
  return RunCaptured(cwd, std::string(MTAC_BINARY) + " " + args, scratch);
}

inline RunResult RunMtac(const TempDir& dir, const std::string& args) {
  return RunMtac(dir.path(), args, dir.path());
}

// `mpirun --oversubscribe -np N mtac ARGS` in `dir` (MTAC_MPIEXEC, tests/CMakeLists.txt), then
// `more` as given: e.g. " : -np 1 " + MTAC_BINARY + " ..." for a rank with other arguments. CI
// runs as root, which OpenMPI refuses unless told: this command line tells it, nothing else.
inline RunResult RunMpirun(const TempDir& dir, int n, const std::string& args,
                           const std::string& more = "") {
  return RunCaptured(dir.path(),
                     std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                         MTAC_MPIEXEC + " --oversubscribe -np " + std::to_string(n) + " " +
                         MTAC_BINARY + " " + args + more,
                     dir.path());
}

// The folder of a tiny pipeline: configs/ (a link to the project's, for the profiles), and
// terrain.yaml (a 2 x 2 curriculum) and rows.yaml (one evaluation row section) to make its
// terrain and evaluation rows from.
inline void WriteTinyTerrainConfigs(const std::filesystem::path& dir) {
  std::filesystem::create_directory_symlink(std::filesystem::path(MTAC_SOURCE_DIR) / "configs",
                                            dir / "configs");
  WriteText(dir / "terrain.yaml",
            "seed: 2\nlayout: curriculum\ncurriculum: {num_rows: 2, num_cols: 2}\n"
            "raster: {border_size_m: 1}\n");
  WriteText(dir / "rows.yaml",
            "seed: 3\nlayout: eval_rows\nraster: {border_size_m: 3}\n"
            "eval_rows: {num_sections: 1, num_realizations: 1}\n");
}

// The sweep of a tiny pipeline, written to `path`: one policy "p" (label P, file `policy_file`)
// on one bumpy row cell (difficulty 1.0, 1 m/s, one trial) with the trial settings `trial` (a
// YAML flow map such as "{time_budget_factor: 0.05}").
inline void WriteTinySweep(const std::filesystem::path& path, const std::string& policy_file,
                           const std::string& trial) {
  WriteText(path,
            "name: tiny\npolicies: [{name: p, label: P, file: " + policy_file +
                "}]\n"
                "rows: {terrain_file: artifacts/terrain/rows.h5, policies: [p], terrain_types: "
                "[bumpy],\n"
                "       difficulty_scales: [1.0], velocities_mps: [1.0], num_trials: 1}\n"
                "trial: " +
                trial + "\n");
}

inline size_t Lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace mtac::testing
