#pragma once
// Data-parallel training (docs/cluster.md): each rank's environment holds its block of the robots,
// and rank 0 writes the checkpoint of the whole batch. Every rank saves its block's state
// (LocomotionEnv::SaveState) into a file of its own in the temporary folder, rank 0 receives the
// files' bytes and merges them (LocomotionEnv::MergeBlockStates) into the state one process of all
// the robots saves.

#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "env/locomotion_env.h"

namespace mtac::stages {

class GatheredEnvState {
 public:
  GatheredEnvState() = default;
  GatheredEnvState(const GatheredEnvState&) = delete;
  GatheredEnvState& operator=(const GatheredEnvState&) = delete;
  ~GatheredEnvState() { Clear(); }

  // A collective: every rank's block state under `group`, kept on rank 0 (replacing the last).
  void Gather(const env::LocomotionEnv& env, const std::string& group);
  // Rank 0, after Gather: the whole batch's state under `group`.
  void Write(h5::Writer& out, const std::string& group) const;

 private:
  void Clear();
  std::vector<std::filesystem::path> blocks_;  // rank 0: one file per rank
};

}  // namespace mtac::stages
