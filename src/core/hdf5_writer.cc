// h5::Writer (core/hdf5_file.h).

#include <algorithm>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hdf5_file.h"

namespace mtac::h5 {
namespace {

// Arrays of at least this many elements are compressed.
constexpr hsize_t kCompressMinElements = 4096;

// Writes one attribute, replacing an existing one of the same name.
void PutAttribute(hid_t file, const std::filesystem::path& path, const std::string& object,
                  const std::string& name, hid_t type, hid_t space, const void* data) {
  const Handle obj(H5Oopen(file, object.c_str(), H5P_DEFAULT));
  if (!obj.valid()) throw Error(path.string() + ": no object " + object + " for attribute " + name);
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  const Handle attr(H5Acreate2(obj.get(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT));
  const herr_t status = !attr.valid() ? -1
                        : H5Sget_simple_extent_npoints(space) == 0
                            ? 0
                            : H5Awrite(attr.get(), type, data);
  if (status < 0) throw Error(path.string() + ": cannot write attribute " + object + "@" + name);
}

// `values` as fixed-length strings of `width` bytes each (the longest plus its terminating NUL).
std::vector<char> PackStrings(const std::vector<std::string>& values, size_t& width) {
  width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> buffer(values.size() * width, '\0');
  for (size_t i = 0; i < values.size(); ++i)
    std::copy(values[i].begin(), values[i].end(),
              buffer.begin() + static_cast<ptrdiff_t>(i * width));
  return buffer;
}

}  // namespace

Writer::Writer(std::filesystem::path path, Mode mode) : path_(std::move(path)) {
  SilenceHdf5();
  temp_path_ = TemporaryPathFor(path_);
  if (path_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    if (ec)
      throw Error(path_.string() + ": cannot create folder " + path_.parent_path().string() + " (" +
                  ec.message() + ")");
  }
  if (mode == Mode::kUpdate) {
    std::error_code ec;
    std::filesystem::copy_file(path_, temp_path_, std::filesystem::copy_options::overwrite_existing,
                               ec);
    if (ec) throw Error(path_.string() + ": cannot copy for update (" + ec.message() + ")");
    const Handle fapl = ChecksummedFileAccess();
    file_ = Handle(H5Fopen(temp_path_.c_str(), H5F_ACC_RDWR, fapl.get()));
    if (!file_.valid()) {
      std::filesystem::remove(temp_path_, ec);
      throw Error(path_.string() + ": cannot open HDF5 file for update");
    }
    return;
  }
  // (The properties are held here: closing them before the error is read would clear it.)
  const Handle fapl = ChecksummedFileAccess();
  const Handle fcpl = CompactAttributesFileCreation();
  file_ = Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()));
  if (!file_.valid()) {
    const std::string reason = LastSystemError();
    H5Eclear2(H5E_DEFAULT);
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    throw Error(path_.string() + ": cannot create " + temp_path_.string() + " (" +
                (reason.empty() ? "HDF5 could not create it" : reason) + ")");
  }
}

Writer::~Writer() {
  file_.Close();
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
}

template <class T>
void Writer::WriteArray(const std::string& name, const T* data, const std::vector<hsize_t>& dims) {
  const Handle space = Dataspace(dims);
  const Handle lcpl = IntermediateGroups();
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  const Handle dcpl = DatasetCreation(dims, count, count >= kCompressMinElements);
  const Handle dset(H5Dcreate2(file_.get(), name.c_str(), NativeType<T>(), space.get(), lcpl.get(),
                               dcpl.get(), H5P_DEFAULT));
  if (!dset.valid()) throw Error(path_.string() + ": cannot create dataset " + name);
  const herr_t status =
      count == 0 ? 0 : H5Dwrite(dset.get(), NativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (status < 0) throw Error(path_.string() + ": cannot write dataset " + name);
}

template void Writer::WriteArray(const std::string&, const float*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const double*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const int32_t*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const int64_t*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const uint8_t*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const int8_t*, const std::vector<hsize_t>&);
template void Writer::WriteArray(const std::string&, const uint64_t*, const std::vector<hsize_t>&);

void Writer::WriteStrings(const std::string& name, const std::vector<std::string>& values) {
  // Fixed-length strings, so that the characters themselves are in the checksummed chunk (a
  // variable-length string's characters live in HDF5's global heap, which has no checksum).
  size_t width = 0;
  const std::vector<char> buffer = PackStrings(values, width);
  WriteFixedStrings(name, buffer.data(), width, {static_cast<hsize_t>(values.size())});
}

void Writer::WriteString(const std::string& name, const std::string& value) {
  WriteFixedStrings(name, value.c_str(), value.size() + 1, {});
}

void Writer::WriteFixedStrings(const std::string& name, const char* data, size_t width,
                               const std::vector<hsize_t>& dims) {
  // A compact dataset must fit its object header (64 KiB): a longer single string is stored as an
  // array of one, in a checksummed chunk (ReadString reads either).
  constexpr size_t kCompactMaxBytes = 60000;
  const std::vector<hsize_t> shape =
      dims.empty() && width > kCompactMaxBytes ? std::vector<hsize_t>{1} : dims;
  hsize_t count = 1;
  for (hsize_t d : shape) count *= d;
  const Handle type = FixedStringType(width);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const Handle space = Dataspace(shape);
  const Handle lcpl = IntermediateGroups();
  const Handle dcpl = DatasetCreation(shape, count, count * width >= kCompressMinElements);
  const Handle dset(H5Dcreate2(file_.get(), name.c_str(), type.get(), space.get(), lcpl.get(),
                               dcpl.get(), H5P_DEFAULT));
  const herr_t status = !dset.valid() ? -1
                        : count == 0
                            ? 0
                            : H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (status < 0) throw Error(path_.string() + ": cannot write dataset " + name);
}

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::string& value) {
  SetAttribute(object, name, std::vector<std::string>{value}, true);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, double value) {
  const Handle space = Dataspace({});
  PutAttribute(file_.get(), path_, object, name, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, int64_t value) {
  const Handle space = Dataspace({});
  PutAttribute(file_.get(), path_, object, name, H5T_NATIVE_INT64, space.get(), &value);
}

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::vector<std::string>& values, bool scalar) {
  // Fixed-length, so that the characters are in the checksummed object header (or dense attribute
  // heap), not in the unchecked global heap of variable-length strings.
  size_t width = 0;
  const std::vector<char> buffer = PackStrings(values, width);
  const Handle type = FixedStringType(width);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const Handle space = Dataspace(
      scalar ? std::vector<hsize_t>{} : std::vector<hsize_t>{static_cast<hsize_t>(values.size())});
  PutAttribute(file_.get(), path_, object, name, type.get(), space.get(), buffer.data());
}

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::vector<double>& values) {
  const Handle space = Dataspace({static_cast<hsize_t>(values.size())});
  PutAttribute(file_.get(), path_, object, name, H5T_NATIVE_DOUBLE, space.get(), values.data());
}

void Writer::CreateGroup(const std::string& name) {
  const Handle lcpl = IntermediateGroups();
  const Handle group(H5Gcreate2(file_.get(), name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!group.valid()) throw Error(path_.string() + ": cannot create group " + name);
}

void Writer::Commit() {
  if (committed_) return;
  if (H5Fclose(file_.release()) < 0) {
    const std::string reason = LastSystemError();
    H5Eclear2(H5E_DEFAULT);
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    throw Error(path_.string() + ": cannot write " + temp_path_.string() + " (" +
                (reason.empty() ? "HDF5 could not flush it" : reason) +
                "); the previous file, if any, is unchanged");
  }
  CommitTemporary(temp_path_, path_);
  committed_ = true;
}

}  // namespace mtac::h5
