#include "cli/training_freshness.h"

#include <cstdio>

#include "core/hdf5_file.h"
#include "core/up_to_date.h"

namespace mtac::cli {

TrainingStart DecideTrainingStart(const std::string& stage, const std::filesystem::path& out,
                                  const ArtifactHeader& header, int64_t max_iterations) {
  Freshness freshness = CheckFreshness(out, header).freshness;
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
