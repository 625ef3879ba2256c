#include "core/up_to_date.h"

#include <hdf5.h>

#include "core/error.h"
#include "core/hdf5_file.h"

namespace mtac {
namespace {

// Multi-line text as one line, lines joined by "; ".
std::string OneLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  for (size_t k = text.find('\n'); k != std::string::npos; k = text.find('\n', k))
    text.replace(k, 1, "; ");
  return text;
}

}  // namespace

FreshnessCheck CheckFreshness(const std::filesystem::path& out, const ArtifactHeader& header) {
  if (!std::filesystem::exists(out)) return {Freshness::kMissing, "no output yet"};
  std::string recorded, recorded_math;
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
    if (reader.HasAttribute("/", "math_environment"))
      recorded_math = reader.GetStringAttribute("/", "math_environment");
  } catch (const Error& e) {
    return {Freshness::kUnreadable, e.what()};
  }
  std::string current;
  try {
    current = ArtifactFingerprint(header);
  } catch (const Error& e) {  // a missing input: the stage itself reports it
    return {Freshness::kStale, e.what()};
  }
  if (recorded != current) {
    if (!header.math_environment.empty() && recorded_math != header.math_environment)
      return {Freshness::kStale, recorded_math.empty()
                                     ? "it was made before mtac recorded its math libraries"
                                     : "it was made under other math libraries (" +
                                           OneLine(recorded_math) + "; now " +
                                           OneLine(header.math_environment) + ")"};
    return {Freshness::kStale, "its config, inputs or stage version changed"};
  }
  if (!complete) return {Freshness::kIncomplete, "an unfinished run"};
  return {Freshness::kUpToDate, "up to date"};
}

}  // namespace mtac
