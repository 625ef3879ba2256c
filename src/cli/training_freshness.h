#pragma once
// Stage skipping for the training commands (train-expert, train-high): an up-to-date, finished
// output is kept; an unfinished run of the same config, or a finished one whose
// train.max_iterations grew, is resumed; anything else trains from scratch.

#include <filesystem>
#include <string>

#include "core/provenance.h"

namespace mtac::cli {

enum class TrainingStart { kSkip, kResume, kFromScratch };

// Decides, and prints the one-line message for kSkip and kResume ("STAGE: OUT is up to date").
TrainingStart DecideTrainingStart(const std::string& stage, const std::filesystem::path& out,
                                  const ArtifactHeader& header, int64_t max_iterations);

}  // namespace mtac::cli
