#pragma once
// Provenance carried by every mtac artifact as root attributes of its HDF5 file:
//   schema (e.g. "mtac.terrain"), schema_version, stage, stage_version, mtac_version, git_commit,
//   git_dirty (0/1), config_yaml (the fully resolved config), seed, created_utc (ISO 8601),
//   input_paths and input_sha256 (one entry per input artifact, in the same order),
//   input_fingerprints, identity_fingerprint, fingerprint, complete (0/1); the stages that
//   simulate also math_environment and math_libraries (sim/math_environment.h).
// stage_version changes when the meaning of a stage's output changes (not with every commit), so
// an artifact stays valid across unrelated commits.
//
// The fingerprint is what makes stage skipping work (core/up_to_date.h): a SHA-256 over the
// schema and its version, the stage and its version, the part of the config that determines the
// content (identity_yaml), the seed, the fingerprints of the inputs and, where the stage simulates,
// the math libraries that can change its numbers (math_environment). It does not depend on when,
// where or by which commit the artifact was made, so a regenerated input with the same meaning
// (same config, same stage version) leaves everything downstream up to date.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac {

struct ArtifactHeader {
  ArtifactHeader() = default;
  ArtifactHeader(std::string schema_, int64_t schema_version_, std::string stage_,
                 int64_t stage_version_, std::string config_yaml_, uint64_t seed_,
                 std::vector<std::filesystem::path> inputs_)
      : schema(std::move(schema_)),
        schema_version(schema_version_),
        stage(std::move(stage_)),
        stage_version(stage_version_),
        config_yaml(std::move(config_yaml_)),
        seed(seed_),
        inputs(std::move(inputs_)) {}
  std::string schema;          // e.g. "mtac.terrain"
  int64_t schema_version = 1;  // layout version of the file
  std::string stage;           // the stage that wrote it, e.g. "terrain"
  int64_t stage_version = 1;   // meaning version of the stage
  std::string config_yaml;     // the resolved config
  uint64_t seed = 0;
  std::vector<std::filesystem::path> inputs;  // input artifacts, hashed when the header is written
  // The part of config_yaml that determines the content (empty: all of it). Training leaves out
  // its budget keys, so a run can be extended by resuming it.
  std::string identity_yaml;
  bool complete = true;  // false for the checkpoints of an unfinished training run
  // Training iterations done (-1: not a training artifact). Part of the published fingerprint,
  // so a checkpoint, the finished policy and an extended run differ for the stages downstream.
  int64_t progress = -1;
  // The math libraries' fingerprint text (empty: the stage does not simulate) and, for the record
  // only, one "role path sha256" line per library.
  std::string math_environment;
  std::vector<std::string> math_libraries;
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
  std::vector<std::string> input_fingerprints;  // empty in artifacts from before fingerprints
};

// The identity fingerprint of an artifact with this header (its inputs must exist): what a stage
// compares to decide whether its own output is up to date. Written as `identity_fingerprint`.
std::string ArtifactFingerprint(const ArtifactHeader& header);
// The published fingerprint (attribute `fingerprint`, what downstream stages see as this input's
// identity): the identity fingerprint, plus progress and completeness for training artifacts.
std::string PublishedFingerprint(const std::string& identity_fingerprint,
                                 const ArtifactHeader& header);
// The fingerprint of an input: an mtac artifact's `fingerprint` attribute, otherwise (any other
// file, such as a URDF, or an artifact from before fingerprints) the SHA-256 of its bytes.
std::string InputFingerprint(const std::filesystem::path& path);

// Writes the root attributes, hashing each input file now.
void WriteProvenance(h5::Writer& writer, const ArtifactHeader& header);
Provenance ReadProvenance(const h5::Reader& reader);

// Refuses an artifact of an unfinished run (root attribute complete = 0): an Error naming the
// file and its iteration, ending with `remedy` (what to run instead).
void RequireComplete(const h5::Reader& reader, const std::string& remedy);
// When `reader`'s artifact recorded `input` among its inputs, checks that the file there now is
// the one it was made from: the same fingerprint (InputFingerprint), or for an artifact written
// before fingerprints were recorded, the same SHA-256. A mismatch is an Error naming both files,
// ending with `remedy`; an input not recorded is not checked.
void CheckRecordedInput(const h5::Reader& reader, const std::filesystem::path& input,
                        const std::string& remedy);
// The same for the provenance read from the artifact at `artifact`.
void CheckRecordedInput(const Provenance& provenance, const std::filesystem::path& artifact,
                        const std::filesystem::path& input, const std::string& remedy);

// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string UtcNowIso8601();

}  // namespace mtac
