#pragma once
// HDF5 artifact I/O over the HDF5 C API (hdf5_writer.cc, hdf5_reader.cc; identifiers are owned by
// core/hdf5_handle.h's Handle, so none stays open on an error path).
//
// Writer creates "PATH.tmp" and Commit() renames it onto PATH, so a failure never leaves a
// half-written artifact and never destroys the previous one; a Writer destroyed without Commit()
// deletes its temporary file. Reader opens an existing file; Reader::OpenArtifact also checks the
// root attributes `schema` and `schema_version` (see core/provenance.h).
//
// Names are HDF5 paths ("/tiles/difficulty"); intermediate groups are created on write. Arrays
// are stored in C (row-major) order with the given dims, strings as fixed-length UTF-8. Every bit
// written is under a checksum, so that a flipped bit is a read error naming the file and the
// object: files use the HDF5 1.10 format (checksummed superblock and object headers, hence
// attributes and compact scalars), and every non-empty array is one chunk with the Fletcher-32
// filter (arrays of 4096 or more elements also shuffled and deflated, lossless). Readers still read
// the files of earlier mtac versions (variable-length strings, no checksums). Every error is an
// mtac::Error naming the file and the object.

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_handle.h"

namespace mtac::h5 {

// Called first in main, before any other HDF5 call: HDF5 then registers no exit-time clean-up
// (which crashes after a failed flush, e.g. on a full disk, where the files were already closed
// or abandoned by mtac's own error handling) and prints no error stack of its own.
void PrepareHdf5();

// An array read back: data in C order and its dims.
template <class T>
struct Array {
  std::vector<T> data;
  std::vector<hsize_t> dims;
  size_t size() const { return data.size(); }
};

class Writer {
 public:
  enum class Mode {
    kCreate,  // a new file (PATH.tmp, renamed onto PATH by Commit)
    kUpdate,  // a copy of the existing PATH to add or replace objects in, renamed back by Commit
  };
  explicit Writer(std::filesystem::path path, Mode mode = Mode::kCreate);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Typed arrays: T is float, double, int32_t, int64_t, int8_t, uint8_t or uint64_t.
  template <class T>
  void WriteArray(const std::string& name, const T* data, const std::vector<hsize_t>& dims);
  template <class T>
  void WriteArray(const std::string& name, const std::vector<T>& data) {
    WriteArray(name, data.data(), {static_cast<hsize_t>(data.size())});
  }
  template <class T>
  void WriteScalar(const std::string& name, T value) {
    WriteArray(name, &value, {});
  }
  void WriteStrings(const std::string& name, const std::vector<std::string>& values);
  void WriteString(const std::string& name, const std::string& value);

  // Attributes on an existing object ("/" for the root). T as for arrays, plus std::string.
  void SetAttribute(const std::string& object, const std::string& name, const std::string& value);
  void SetAttribute(const std::string& object, const std::string& name, const char* value) {
    SetAttribute(object, name, std::string(value));
  }
  void SetAttribute(const std::string& object, const std::string& name, double value);
  void SetAttribute(const std::string& object, const std::string& name, int64_t value);
  // `scalar`: a scalar attribute (one string) rather than an array of them.
  void SetAttribute(const std::string& object, const std::string& name,
                    const std::vector<std::string>& values, bool scalar = false);
  void SetAttribute(const std::string& object, const std::string& name,
                    const std::vector<double>& values);

  void CreateGroup(const std::string& name);

  // Closes the file and renames it onto the final path.
  void Commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  void WriteFixedStrings(const std::string& name, const char* data, size_t width,
                         const std::vector<hsize_t>& dims);
  Handle file_;
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  bool committed_ = false;
};

class Reader {
 public:
  // Opens any readable HDF5 file; fails clearly for a missing, truncated or non-HDF5 file.
  explicit Reader(std::filesystem::path path);
  // Opens an artifact and checks its root `schema` equals `schema` and `schema_version` is at
  // most `max_version` (and at least 1).
  static Reader OpenArtifact(const std::filesystem::path& path, const std::string& schema,
                             int64_t max_version);
  Reader(Reader&& other) noexcept = default;
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  bool Has(const std::string& name) const;
  template <class T>
  Array<T> ReadArray(const std::string& name) const;
  template <class T>
  T ReadScalar(const std::string& name) const;
  std::vector<std::string> ReadStrings(const std::string& name) const;
  std::string ReadString(const std::string& name) const;

  // The datasets under `group`, at any depth, as full paths in name order.
  std::vector<std::string> ListDatasets(const std::string& group) const;
  // A numeric dataset's element type as the T of ReadArray that holds it exactly: "float",
  // "double", "int8", "uint8", "int32", "int64" or "uint64"; "" for any other dataset.
  std::string ElementType(const std::string& name) const;

  bool HasAttribute(const std::string& object, const std::string& name) const;
  std::string GetStringAttribute(const std::string& object, const std::string& name) const;
  double GetDoubleAttribute(const std::string& object, const std::string& name) const;
  int64_t GetIntAttribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> GetStringsAttribute(const std::string& object,
                                               const std::string& name) const;
  std::vector<double> GetDoublesAttribute(const std::string& object, const std::string& name) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void Fail(const std::string& what) const;
  Handle OpenDataset(const std::string& name) const;
  Handle OpenAttribute(const std::string& object, const std::string& name) const;
  Handle file_;
  std::filesystem::path path_;
};

}  // namespace mtac::h5
