#include "core/up_to_date.h"

#include <hdf5.h>

#include "core/error.h"
#include "core/hdf5_file.h"

namespace mtac {

FreshnessCheck CheckFreshness(const std::filesystem::path& out, const ArtifactHeader& header) {
  if (!std::filesystem::exists(out)) return {Freshness::kMissing, "no output yet"};
  std::string recorded;
  bool complete = false;
  try {
    const h5::Reader reader(out);
    if (!reader.HasAttribute("/", "fingerprint"))
      return {Freshness::kStale, "written before fingerprints were recorded"};
    // Files stamped before identity fingerprints existed carry the identity as `fingerprint`.
    recorded = reader.GetStringAttribute("/", reader.HasAttribute("/", "identity_fingerprint")
                                                  ? "identity_fingerprint"
                                                  : "fingerprint");
    complete = reader.HasAttribute("/", "complete") && reader.GetIntAttribute("/", "complete") == 1;
  } catch (const Error&) {
    return {Freshness::kMissing, "the existing file is not a readable artifact"};
  }
  std::string current;
  try {
    current = ArtifactFingerprint(header);
  } catch (const Error& e) {  // a missing input: the stage itself reports it
    return {Freshness::kStale, e.what()};
  }
  if (recorded != current)
    return {Freshness::kStale, "its config, inputs or stage version changed"};
  if (!complete) return {Freshness::kIncomplete, "an unfinished run"};
  return {Freshness::kUpToDate, "up to date"};
}

}  // namespace mtac
