#include "core/provenance.h"

#include <ctime>

#include <hdf5.h>

#include "core/error.h"
#include "core/sha256.h"
#include "core/version.h"

namespace mtac {

std::string UtcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string InputFingerprint(const std::filesystem::path& path) {
  if (H5Fis_hdf5(path.c_str()) > 0) {
    const h5::Reader reader(path);
    if (reader.HasAttribute("/", "fingerprint"))
      return reader.GetStringAttribute("/", "fingerprint");
  }
  return Sha256File(path);
}

namespace {

std::string FingerprintOf(const ArtifactHeader& header,
                          const std::vector<std::string>& input_fingerprints) {
  // Length-prefixed fields, so that no two different headers give the same text.
  std::string text;
  auto field = [&](const std::string& name, const std::string& value) {
    text += name + " " + std::to_string(value.size()) + "\n" + value + "\n";
  };
  field("schema", header.schema);
  field("schema_version", std::to_string(header.schema_version));
  field("stage", header.stage);
  field("stage_version", std::to_string(header.stage_version));
  field("config", header.identity_yaml.empty() ? header.config_yaml : header.identity_yaml);
  field("seed", std::to_string(header.seed));
  for (const std::string& f : input_fingerprints) field("input", f);
  if (!header.math_environment.empty()) field("math_environment", header.math_environment);
  return Sha256Hex(text);
}

}  // namespace

std::string PublishedFingerprint(const std::string& identity_fingerprint,
                                 const ArtifactHeader& header) {
  if (header.progress < 0 && header.complete) return identity_fingerprint;
  return Sha256Hex(identity_fingerprint + "\nprogress " + std::to_string(header.progress) +
                   "\ncomplete " + (header.complete ? "1" : "0") + "\n");
}

std::string ArtifactFingerprint(const ArtifactHeader& header) {
  std::vector<std::string> inputs;
  for (const auto& input : header.inputs) inputs.push_back(InputFingerprint(input));
  return FingerprintOf(header, inputs);
}

void WriteProvenance(h5::Writer& writer, const ArtifactHeader& header) {
  std::vector<std::string> paths;
  std::vector<std::string> hashes;
  std::vector<std::string> fingerprints;
  for (const auto& input : header.inputs) {
    paths.push_back(input.string());
    hashes.push_back(Sha256File(input));
    fingerprints.push_back(InputFingerprint(input));
  }
  writer.SetAttribute("/", "schema", header.schema);
  writer.SetAttribute("/", "schema_version", header.schema_version);
  writer.SetAttribute("/", "stage", header.stage);
  writer.SetAttribute("/", "stage_version", header.stage_version);
  writer.SetAttribute("/", "mtac_version", version_info::kMtacVersion);
  writer.SetAttribute("/", "git_commit", version_info::kGitCommit);
  writer.SetAttribute("/", "git_dirty", int64_t{version_info::kGitDirty ? 1 : 0});
  writer.SetAttribute("/", "config_yaml", header.config_yaml);
  writer.SetAttribute("/", "seed", static_cast<int64_t>(header.seed));
  writer.SetAttribute("/", "created_utc", UtcNowIso8601());
  writer.SetAttribute("/", "input_paths", paths);
  writer.SetAttribute("/", "input_sha256", hashes);
  writer.SetAttribute("/", "input_fingerprints", fingerprints);
  if (!header.math_environment.empty()) {
    writer.SetAttribute("/", "math_environment", header.math_environment);
    writer.SetAttribute("/", "math_libraries", header.math_libraries);
  }
  const std::string identity = FingerprintOf(header, fingerprints);
  writer.SetAttribute("/", "identity_fingerprint", identity);
  writer.SetAttribute("/", "fingerprint", PublishedFingerprint(identity, header));
  writer.SetAttribute("/", "complete", int64_t{header.complete ? 1 : 0});
}

Provenance ReadProvenance(const h5::Reader& reader) {
  Provenance p;
  p.schema = reader.GetStringAttribute("/", "schema");
  p.schema_version = reader.GetIntAttribute("/", "schema_version");
  p.stage = reader.GetStringAttribute("/", "stage");
  p.stage_version = reader.GetIntAttribute("/", "stage_version");
  p.mtac_version = reader.GetStringAttribute("/", "mtac_version");
  p.git_commit = reader.GetStringAttribute("/", "git_commit");
  p.git_dirty = reader.GetIntAttribute("/", "git_dirty") != 0;
  p.config_yaml = reader.GetStringAttribute("/", "config_yaml");
  p.seed = static_cast<uint64_t>(reader.GetIntAttribute("/", "seed"));
  p.created_utc = reader.GetStringAttribute("/", "created_utc");
  p.input_paths = reader.GetStringsAttribute("/", "input_paths");
  p.input_sha256 = reader.GetStringsAttribute("/", "input_sha256");
  if (reader.HasAttribute("/", "input_fingerprints"))
    p.input_fingerprints = reader.GetStringsAttribute("/", "input_fingerprints");
  return p;
}

void RequireComplete(const h5::Reader& reader, const std::string& remedy) {
  if (!reader.HasAttribute("/", "complete") || reader.GetIntAttribute("/", "complete") == 1) return;
  const std::string at =
      reader.Has("/progress/iteration")
          ? " at iteration " + std::to_string(reader.ReadScalar<int64_t>("/progress/iteration"))
          : "";
  throw Error(reader.path().string() + ": an unfinished run (complete = 0" + at + "); " + remedy);
}

void CheckRecordedInput(const h5::Reader& reader, const std::filesystem::path& input,
                        const std::string& remedy) {
  CheckRecordedInput(ReadProvenance(reader), reader.path(), input, remedy);
}

void CheckRecordedInput(const Provenance& provenance, const std::filesystem::path& artifact,
                        const std::filesystem::path& input, const std::string& remedy) {
  const bool by_fingerprint = !provenance.input_fingerprints.empty();
  const std::vector<std::string>& recorded =
      by_fingerprint ? provenance.input_fingerprints : provenance.input_sha256;
  for (size_t k = 0; k < provenance.input_paths.size() && k < recorded.size(); ++k) {
    if (provenance.input_paths[k] != input.string()) continue;
    const std::string now = by_fingerprint ? InputFingerprint(input) : Sha256File(input);
    if (now != recorded[k])
      throw Error(artifact.string() + ": its input " + input.string() +
                  " has changed since it was written (" +
                  (by_fingerprint ? "fingerprint " : "SHA-256 ") + recorded[k].substr(0, 12) +
                  " then, " + now.substr(0, 12) + " now); " + remedy);
  }
}

}  // namespace mtac
