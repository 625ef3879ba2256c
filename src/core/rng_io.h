#pragma once
// Saving and loading random-stream states in HDF5, so that a resumed run draws exactly what an
// uninterrupted one would. A stream's state is its four xoshiro256** words and Box-Muller's
// cached second normal. One stream under GROUP: GROUP/state (4), GROUP/has_cached_normal and
// GROUP/cached_normal (scalars); n streams: GROUP/state (n x 4), GROUP/has_cached_normal (n),
// GROUP/cached_normal (n).

#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/rng.h"

namespace mtac {

void WriteRng(h5::Writer& writer, const std::string& group, const Rng& rng);
// Errors name the file and dataset when a shape differs.
void ReadRng(const h5::Reader& reader, const std::string& group, Rng& rng);

void WriteRngs(h5::Writer& writer, const std::string& group, const std::vector<const Rng*>& rngs);
// `rngs` must have as many streams as were written; an error names the file and group if not.
void ReadRngs(const h5::Reader& reader, const std::string& group, const std::vector<Rng*>& rngs);

}  // namespace mtac
