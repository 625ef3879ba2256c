#include "cli/training_freshness.h"

#include <cstdio>

#include "core/error.h"
#include "core/hdf5_file.h"
#include "core/up_to_date.h"

namespace mtac::cli {

TrainingStart DecideTrainingStart(const std::string& stage, const std::filesystem::path& out,
                                  const ArtifactHeader& header, int64_t max_iterations) {
  const FreshnessCheck check = CheckFreshness(out, header);
  // Hours of training may be in a damaged checkpoint: it is not overwritten unasked.
  if (check.freshness == Freshness::kUnreadable)
    throw Error(stage + ": " + out.string() + " is there but cannot be read (" + check.reason +
                "); move it away, or pass --force to train from scratch over it");
  Freshness freshness = check.freshness;
  if (freshness == Freshness::kUpToDate &&
      h5::Reader(out).ReadScalar<int64_t>("/progress/iteration") < max_iterations)
    freshness = Freshness::kIncomplete;
  if (freshness == Freshness::kUpToDate) {
    std::printf("%s: %s is up to date\n", stage.c_str(), out.c_str());
    return TrainingStart::kSkip;
  }
  if (freshness == Freshness::kIncomplete) {
    std::printf("%s: %s is an unfinished run of this config; resuming it\n", stage.c_str(),
                out.c_str());
    return TrainingStart::kResume;
  }
  return TrainingStart::kFromScratch;
}

}  // namespace mtac::cli
