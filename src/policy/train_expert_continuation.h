#pragma once
// Continuing a training run under an edited config. A stored run of config A, k iterations long,
// is continued by config B when B differs from A only in the training budget (train.*) and in
// schedules whose changes start after iteration k (reward_schedule,
// only_positive_rewards_until_iteration): iterations 1..k of B are then exactly those of A, so
// the continued run is the one B gives uninterrupted. This is how a curriculum is extended.

#include <filesystem>
#include <string>

#include "core/hdf5_file.h"
#include "policy/train_expert_config.h"

namespace mtac::policy {

// "" when `config` continues a run of `stored` that has done `iterations_done` iterations, else
// why not (one line).
std::string ContinuationProblem(const TrainExpertConfig& stored, const TrainExpertConfig& config,
                                long iterations_done);

// "" when the policy file open in `reader` holds a run that `config` continues: current for its
// own config (same stage and schema versions, same input files) and trained with a config that
// `config` continues (ContinuationProblem). Else why not, in one line.
std::string ResumeProblem(const h5::Reader& reader, const TrainExpertConfig& config);

// As ResumeProblem for the file `out`, which must also be fewer than config.train.max_iterations
// iterations long (something left to train).
std::string StoredRunProblem(const std::filesystem::path& out, const TrainExpertConfig& config);

}  // namespace mtac::policy
