#pragma once
// Provenance carried by every mtac artifact as root attributes of its HDF5 file:
//   schema (e.g. "mtac.terrain"), schema_version, stage, stage_version, mtac_version, git_commit,
//   git_dirty (0/1), config_yaml (the fully resolved config), seed, created_utc (ISO 8601),
//   input_paths and input_sha256 (one entry per input artifact, in the same order).
// stage_version changes when the meaning of a stage's output changes (not with every commit), so
// an artifact stays valid across unrelated commits.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac {

struct ArtifactHeader {
  std::string schema;          // e.g. "mtac.terrain"
  int64_t schema_version = 1;  // layout version of the file
  std::string stage;           // the stage that wrote it, e.g. "terrain"
  int64_t stage_version = 1;   // meaning version of the stage
  std::string config_yaml;     // the resolved config
  uint64_t seed = 0;
  std::vector<std::filesystem::path> inputs;  // input artifacts, hashed when the header is written
};

struct Provenance {
  std::string schema;
  int64_t schema_version = 0;
  std::string stage;
  int64_t stage_version = 0;
  std::string mtac_version;
  std::string git_commit;
  bool git_dirty = false;
  std::string config_yaml;
  uint64_t seed = 0;
  std::string created_utc;
  std::vector<std::string> input_paths;
  std::vector<std::string> input_sha256;
};

// Writes the root attributes, hashing each input file now.
void WriteProvenance(h5::Writer& writer, const ArtifactHeader& header);
Provenance ReadProvenance(const h5::Reader& reader);

// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string UtcNowIso8601();

}  // namespace mtac
