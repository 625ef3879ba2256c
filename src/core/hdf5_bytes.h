#pragma once
// HDF5 files as bytes, to send them between processes (data-parallel training, docs/cluster.md:
// each rank saves its block of the state, rank 0 merges the blocks). HDF5 writes and reads files,
// so the bytes pass through files in the temporary folder, which are removed again.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac::h5 {

// The bytes of the HDF5 file that `write` writes.
std::string FileBytes(const std::function<void(Writer&)>& write);

// HDF5 files given as bytes (FileBytes), open for reading while this object lives.
class OpenedBytes {
 public:
  explicit OpenedBytes(const std::vector<std::string>& files);
  OpenedBytes(const OpenedBytes&) = delete;
  OpenedBytes& operator=(const OpenedBytes&) = delete;
  ~OpenedBytes();
  // One reader per file, in order.
  const std::vector<const Reader*>& readers() const { return views_; }

 private:
  std::vector<std::filesystem::path> paths_;
  std::vector<std::unique_ptr<Reader>> readers_;
  std::vector<const Reader*> views_;
};

}  // namespace mtac::h5
