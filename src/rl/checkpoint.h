#pragma once
// PPO checkpoints as HDF5 artifacts, schema "mtac.checkpoint" version 1
// (docs/checkpoint_schema.md): actor, critic and std parameters, Adam moments and step, learning
// rate, every random stream of the learner and the iteration counter. Loading into a learner built
// from the same config restores it bit for bit; a checkpoint whose networks differ from the
// learner's, or a truncated or foreign file, is an mtac::Error of one line naming the file and the
// dataset.

#include <filesystem>

#include "core/hdf5_file.h"
#include "core/provenance.h"
#include "rl/actor_critic.h"
#include "rl/on_policy_runner.h"

namespace mtac::rl {

inline constexpr char kCheckpointSchema[] = "mtac.checkpoint";
inline constexpr int64_t kCheckpointSchemaVersion = 1;

// Writes the runner's learning state atomically (PATH.tmp, then rename). `header` supplies the
// stage, stage version, resolved config, seed and inputs; schema and version are set here.
void SaveCheckpoint(const OnPolicyRunner& runner, const std::filesystem::path& path,
                    ArtifactHeader header);

// Restores the learning state saved by SaveCheckpoint into a runner built with the same network
// shapes and num_work_shards, and the episode statistics of the log (files before 2026-12-18 have
// none: they restart from none).
void LoadCheckpoint(const std::filesystem::path& path, OnPolicyRunner& runner);

// The learner state of a checkpoint written into, or read from, a file of another schema (the
// policy artifacts of train-expert and train-high embed it at the root). Reading checks the
// network shapes first and changes nothing on failure.
void WriteLearnerState(const OnPolicyRunner& runner, h5::Writer& writer);
void ReadLearnerState(const h5::Reader& reader, OnPolicyRunner& runner);
// The same for a bare learner driven without an OnPolicyRunner (train-high), with the iteration
// counter passed explicitly.
void WriteLearnerState(const Ppo& ppo, int64_t iteration, h5::Writer& writer);
void ReadLearnerState(const h5::Reader& reader, Ppo& ppo, int64_t& iteration);
void ReadPolicyParameters(const h5::Reader& reader, ActorCritic& model);

// Reads only the network parameters and std of a checkpoint into `model` (for inference), with
// the same shape checks.
void LoadPolicyParameters(const std::filesystem::path& path, ActorCritic& model);

}  // namespace mtac::rl
