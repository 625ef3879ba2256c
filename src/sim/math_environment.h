#pragma once
// The math libraries this process runs with, as far as they can change simulated results
// (docs/building.md, "Math libraries"): Simbody calls LAPACK's LU inverse (dgetrf, dgetri; SimTK
// inverts matrices larger than 3 x 3 that way) while stepping, and two LAPACK builds round
// differently, so trajectories diverge within a second. mtac's executables pin the reference
// BLAS / LAPACK and the Release Simbody by DT_RPATH; this records what was actually loaded.
//
// Artifacts of the stages that simulate record `fingerprint_text` (it is part of their
// fingerprint, so a file made under other libraries is stale) and the files' SHA-256.

#include <string>
#include <vector>

#include "core/provenance.h"

namespace mtac::sim {

struct MathLibrary {
  std::string role;    // "blas", "lapack", "openblas", "simbody"
  std::string path;    // resolved file (symbolic links followed)
  std::string sha256;  // of the file
};

struct MathEnvironment {
  std::vector<MathLibrary> libraries;  // sorted by role, then path
  std::string simbody_build;           // the Release build's recipe and source, or "unknown"
  // One line per library (role, file name with its version, directory) plus the Simbody build;
  // no hashes and no build dates, so equal libraries give equal text on any machine.
  std::string fingerprint_text;
};

// Inspects the shared objects loaded into this process (once; cached).
const MathEnvironment& CurrentMathEnvironment();

// Sets header.math_environment and header.math_libraries from CurrentMathEnvironment().
void StampMathEnvironment(ArtifactHeader& header);

}  // namespace mtac::sim
