#pragma once
// HDF5 identifiers that close themselves, so that no error path leaves a file, dataset,
// attribute, dataspace, datatype or property list open (an identifier left open at exit makes
// HDF5's own clean-up crash), and the types and property lists mtac's files use. Internal to
// core/hdf5_file.h's Reader and Writer.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mtac::h5 {

// Owns one identifier (closed by H5Idec_ref, which closes any kind when its count drops to zero).
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { Close(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      Close();
      id_ = std::exchange(other.id_, -1);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  // Gives up ownership (the caller closes the identifier).
  hid_t release() { return std::exchange(id_, -1); }
  bool valid() const { return id_ >= 0; }
  // Closes now; false when HDF5 reports an error (a file that could not be flushed).
  bool Close() {
    if (id_ < 0) return true;
    return H5Idec_ref(std::exchange(id_, -1)) >= 0;
  }

 private:
  hid_t id_ = -1;
};

// The native HDF5 type of T (float, double, int32_t, int64_t, uint8_t, int8_t, uint64_t); a
// library constant, not to be closed.
template <class T>
hid_t NativeType() {
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, uint8_t>) return H5T_NATIVE_UINT8;
  if constexpr (std::is_same_v<T, int8_t>) return H5T_NATIVE_INT8;
  if constexpr (std::is_same_v<T, uint64_t>) return H5T_NATIVE_UINT64;
}

// HDF5 prints its own error stack to stderr by default; mtac reports errors itself.
void SilenceHdf5();
// A variable-length UTF-8 string type.
Handle StringType();
// A fixed-length string type of `width` bytes.
Handle FixedStringType(size_t width);
// A scalar dataspace for empty dims, else a simple one.
Handle Dataspace(const std::vector<hsize_t>& dims);
// Link-creation properties that create missing parent groups.
Handle IntermediateGroups();
// File-access properties for the files mtac writes: the HDF5 1.10 file format (fixed, whatever
// the installed library's own latest is), whose
// superblock, object headers (attributes, compact datasets) and chunk indexes carry checksums.
Handle ChecksummedFileAccess();
// File-creation properties that keep the root group's attributes in its object header (compact
// storage, under the header's checksum) however many there are: in HDF5's dense storage, an
// attribute over 4 KiB (such as config_yaml) would be a "huge object" without a checksum. An
// attribute over 64 KiB cannot be compact; mtac writes none that large.
Handle CompactAttributesFileCreation();
// Dataset-creation properties for `dims` of `count` elements: a scalar is stored compact (inside
// its checksummed object header); a non-empty array as one chunk with the Fletcher-32 checksum
// filter, after byte shuffling and deflate when `compress`; an empty array as it is.
Handle DatasetCreation(const std::vector<hsize_t>& dims, hsize_t count, bool compress);
// The operating system's reason for the last failed HDF5 call, e.g. "No space left on device"
// (from HDF5's error stack, without clearing it); empty when it recorded none.
std::string LastSystemError();
// Whether the last HDF5 call failed on a checksum; clears HDF5's error stack.
bool LastFailureWasChecksum();
inline constexpr char kChecksumHint[] = "checksum mismatch: the file is corrupted";
// Why the last HDF5 call failed, for a message: kChecksumHint when a checksum did not match, else
// "truncated or corrupt?". Clears HDF5's error stack.
std::string LastFailureHint();

}  // namespace mtac::h5
