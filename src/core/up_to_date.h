#pragma once
// Stage skipping: a stage whose output exists, was written with the fingerprint the stage would
// write now (same schema, stage version, identity config, seed and input fingerprints; see
// core/provenance.h) and is complete, is up to date and is not run again.

#include <filesystem>
#include <string>

#include "core/provenance.h"

namespace mtac {

enum class Freshness {
  kMissing,     // no output yet
  kUnreadable,  // a file is there, but not a readable artifact (truncated, corrupt, foreign)
  kStale,       // written from another config, input or stage version
  kIncomplete,  // same fingerprint, but an unfinished run (resumable)
  kUpToDate,
};

struct FreshnessCheck {
  Freshness freshness = Freshness::kMissing;
  std::string reason;  // one line for the user, e.g. "up to date"
};

FreshnessCheck CheckFreshness(const std::filesystem::path& out, const ArtifactHeader& header);

}  // namespace mtac
