#pragma once
// One group assembled from the same group of several files: data-parallel training saves each
// rank's block of robots on its own, and rank 0 writes the checkpoint of the whole batch from them
// (docs/cluster.md).

#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac::h5 {

// Writes into `out` every dataset under `group` of parts[0] (at the same path): a scalar as in
// parts[0], an array as the concatenation along its first axis of that dataset in every part, in
// order. The parts must hold the same numeric datasets with the same types and trailing
// dimensions; anything else is an mtac::Error naming the file and the dataset. Attributes are not
// copied.
void ConcatenateDatasets(const std::vector<const Reader*>& parts, const std::string& group,
                         Writer& out);
// The same for the one dataset `name`.
void ConcatenateDataset(const std::vector<const Reader*>& parts, const std::string& name,
                        Writer& out);

}  // namespace mtac::h5
