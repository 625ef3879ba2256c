#include "core/hdf5_file.h"

#include <cstdio>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mtac::h5 {
namespace {

// Arrays of at least this many elements are compressed.
constexpr hsize_t kCompressMinElements = 4096;

// HDF5 prints its own error stack to stderr by default; mtac reports errors itself.
void SilenceHdf5() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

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

// A variable-length UTF-8 string type; the caller closes it.
hid_t StringType() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

hid_t Dataspace(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return H5Screate(H5S_SCALAR);
  return H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
}

// Link-creation properties that create missing parent groups; the caller closes it.
hid_t IntermediateGroups() {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  return lcpl;
}

// Reads strings from a dataset or attribute of a string type (variable or fixed length).
template <class ReadFn>
std::vector<std::string> ReadStringData(hid_t stored_type, hid_t space, ReadFn read) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<std::string> out;
  if (n <= 0) return out;
  out.reserve(static_cast<size_t>(n));
  if (H5Tis_variable_str(stored_type) > 0) {
    std::vector<char*> buffer(static_cast<size_t>(n), nullptr);
    hid_t mem = StringType();
    const bool ok = read(mem, buffer.data()) >= 0;
    for (char* s : buffer) out.emplace_back(s ? s : "");
    if (ok) H5Dvlen_reclaim(mem, space, H5P_DEFAULT, buffer.data());
    H5Tclose(mem);
    if (!ok) out.clear();
    if (!ok) throw Error("string read failed");
  } else {
    const size_t width = H5Tget_size(stored_type);
    std::vector<char> buffer(static_cast<size_t>(n) * width + 1, '\0');
    hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, width);
    const bool ok = read(mem, buffer.data()) >= 0;
    H5Tclose(mem);
    if (!ok) throw Error("string read failed");
    for (hssize_t i = 0; i < n; ++i) {
      const char* s = buffer.data() + i * width;
      size_t len = 0;
      while (len < width && s[len] != '\0') ++len;
      out.emplace_back(s, len);
    }
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writer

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
    file_ = H5Fopen(temp_path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) {
      std::filesystem::remove(temp_path_, ec);
      throw Error(path_.string() + ": cannot open HDF5 file for update");
    }
    return;
  }
  file_ = H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw Error(temp_path_.string() + ": cannot create HDF5 file");
}

Writer::~Writer() {
  if (file_ >= 0) H5Fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
}

template <class T>
void Writer::WriteArray(const std::string& name, const T* data, const std::vector<hsize_t>& dims) {
  hid_t space = Dataspace(dims);
  hid_t lcpl = IntermediateGroups();
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  // Large arrays are stored as one chunk with byte shuffling and deflate (lossless).
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (count >= kCompressMinElements && !dims.empty()) {
    H5Pset_chunk(dcpl, static_cast<int>(dims.size()), dims.data());
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 4);
  }
  hid_t dset = H5Dcreate2(file_, name.c_str(), NativeType<T>(), space, lcpl, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Pclose(lcpl);
  H5Sclose(space);
  if (dset < 0) throw Error(path_.string() + ": cannot create dataset " + name);
  herr_t status =
      count == 0 ? 0 : H5Dwrite(dset, NativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(dset);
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
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const auto& v : values) pointers.push_back(v.c_str());
  hid_t type = StringType();
  hid_t space = Dataspace({static_cast<hsize_t>(values.size())});
  hid_t lcpl = IntermediateGroups();
  hid_t dset = H5Dcreate2(file_, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  herr_t status = dset < 0 ? -1
                  : values.empty()
                      ? 0
                      : H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
  if (dset >= 0) H5Dclose(dset);
  H5Sclose(space);
  H5Tclose(type);
  if (status < 0) throw Error(path_.string() + ": cannot write dataset " + name);
}

void Writer::WriteString(const std::string& name, const std::string& value) {
  const char* pointer = value.c_str();
  hid_t type = StringType();
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t lcpl = IntermediateGroups();
  hid_t dset = H5Dcreate2(file_, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  herr_t status = dset < 0 ? -1 : H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer);
  if (dset >= 0) H5Dclose(dset);
  H5Sclose(space);
  H5Tclose(type);
  if (status < 0) throw Error(path_.string() + ": cannot write dataset " + name);
}

namespace {

// Writes one attribute, replacing an existing one of the same name.
void PutAttribute(hid_t file, const std::filesystem::path& path, const std::string& object,
                  const std::string& name, hid_t type, hid_t space, const void* data) {
  hid_t obj = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (obj < 0) throw Error(path.string() + ": no object " + object + " for attribute " + name);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = attr < 0                                   ? -1
                  : H5Sget_simple_extent_npoints(space) == 0 ? 0
                                                             : H5Awrite(attr, type, data);
  if (attr >= 0) H5Aclose(attr);
  H5Oclose(obj);
  if (status < 0) throw Error(path.string() + ": cannot write attribute " + object + "@" + name);
}

}  // namespace

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::string& value) {
  const char* pointer = value.c_str();
  hid_t type = StringType();
  hid_t space = H5Screate(H5S_SCALAR);
  PutAttribute(file_, path_, object, name, type, space, &pointer);
  H5Sclose(space);
  H5Tclose(type);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  PutAttribute(file_, path_, object, name, H5T_NATIVE_DOUBLE, space, &value);
  H5Sclose(space);
}

void Writer::SetAttribute(const std::string& object, const std::string& name, int64_t value) {
  hid_t space = H5Screate(H5S_SCALAR);
  PutAttribute(file_, path_, object, name, H5T_NATIVE_INT64, space, &value);
  H5Sclose(space);
}

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::vector<std::string>& values) {
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  hid_t type = StringType();
  hid_t space = Dataspace({static_cast<hsize_t>(values.size())});
  PutAttribute(file_, path_, object, name, type, space, pointers.data());
  H5Sclose(space);
  H5Tclose(type);
}

void Writer::SetAttribute(const std::string& object, const std::string& name,
                          const std::vector<double>& values) {
  hid_t space = Dataspace({static_cast<hsize_t>(values.size())});
  PutAttribute(file_, path_, object, name, H5T_NATIVE_DOUBLE, space, values.data());
  H5Sclose(space);
}

void Writer::CreateGroup(const std::string& name) {
  hid_t lcpl = IntermediateGroups();
  hid_t group = H5Gcreate2(file_, name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (group < 0) throw Error(path_.string() + ": cannot create group " + name);
  H5Gclose(group);
}

void Writer::Commit() {
  if (committed_) return;
  if (H5Fclose(file_) < 0) {
    file_ = -1;
    throw Error(temp_path_.string() + ": cannot close HDF5 file");
  }
  file_ = -1;
  CommitTemporary(temp_path_, path_);
  committed_ = true;
}

// ---------------------------------------------------------------------------------------------
// Reader

Reader::Reader(std::filesystem::path path) : path_(std::move(path)) {
  SilenceHdf5();
  if (!std::filesystem::exists(path_)) Fail("file not found");
  if (H5Fis_hdf5(path_.c_str()) <= 0) Fail("not an HDF5 file");
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) Fail("cannot open HDF5 file (truncated or corrupt?)");
}

Reader Reader::OpenArtifact(const std::filesystem::path& path, const std::string& schema,
                            int64_t max_version) {
  Reader reader(path);
  if (!reader.HasAttribute("/", "schema"))
    reader.Fail("not an mtac artifact (no root attribute 'schema'; truncated or corrupt?)");
  const std::string found = reader.GetStringAttribute("/", "schema");
  if (found != schema) reader.Fail("schema is '" + found + "', expected '" + schema + "'");
  const int64_t version = reader.GetIntAttribute("/", "schema_version");
  if (version < 1 || version > max_version)
    reader.Fail("schema_version " + std::to_string(version) + " of '" + schema +
                "' is not supported (this mtac reads versions 1 to " + std::to_string(max_version) +
                ")");
  return reader;
}

Reader::~Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

Reader::Reader(Reader&& other) noexcept : file_(other.file_), path_(std::move(other.path_)) {
  other.file_ = -1;
}

void Reader::Fail(const std::string& what) const { throw Error(path_.string() + ": " + what); }

bool Reader::Has(const std::string& name) const {
  // Check each link along the path, as H5Lexists requires.
  size_t pos = 0;
  while (true) {
    pos = name.find('/', pos + 1);
    const std::string prefix = name.substr(0, pos);
    if (!prefix.empty() && prefix != "/" && H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (pos == std::string::npos) return true;
  }
}

hid_t Reader::OpenDataset(const std::string& name) const {
  if (!Has(name)) Fail("missing dataset " + name);
  hid_t dset = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  if (dset < 0) Fail("cannot open dataset " + name + " (truncated or corrupt?)");
  return dset;
}

template <class T>
Array<T> Reader::ReadArray(const std::string& name) const {
  hid_t dset = OpenDataset(name);
  hid_t space = H5Dget_space(dset);
  const int rank = H5Sget_simple_extent_ndims(space);
  Array<T> out;
  out.dims.resize(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  hid_t type = H5Dget_type(dset);
  const H5T_class_t type_class = H5Tget_class(type);
  H5Tclose(type);
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) {
    H5Dclose(dset);
    Fail("dataset " + name + " is not numeric");
  }
  out.data.resize(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  const herr_t status = out.data.empty() ? 0
                                         : H5Dread(dset, NativeType<T>(), H5S_ALL, H5S_ALL,
                                                   H5P_DEFAULT, out.data.data());
  H5Dclose(dset);
  if (status < 0) Fail("cannot read dataset " + name + " (truncated or corrupt?)");
  return out;
}

template Array<float> Reader::ReadArray(const std::string&) const;
template Array<double> Reader::ReadArray(const std::string&) const;
template Array<int32_t> Reader::ReadArray(const std::string&) const;
template Array<int64_t> Reader::ReadArray(const std::string&) const;
template Array<uint8_t> Reader::ReadArray(const std::string&) const;
template Array<int8_t> Reader::ReadArray(const std::string&) const;
template Array<uint64_t> Reader::ReadArray(const std::string&) const;

template <class T>
T Reader::ReadScalar(const std::string& name) const {
  Array<T> a = ReadArray<T>(name);
  if (a.data.size() != 1) Fail("dataset " + name + " is not a scalar");
  return a.data[0];
}

template float Reader::ReadScalar(const std::string&) const;
template double Reader::ReadScalar(const std::string&) const;
template int32_t Reader::ReadScalar(const std::string&) const;
template int64_t Reader::ReadScalar(const std::string&) const;
template uint8_t Reader::ReadScalar(const std::string&) const;
template uint64_t Reader::ReadScalar(const std::string&) const;

std::vector<std::string> Reader::ReadStrings(const std::string& name) const {
  hid_t dset = OpenDataset(name);
  hid_t type = H5Dget_type(dset);
  hid_t space = H5Dget_space(dset);
  std::vector<std::string> out;
  try {
    if (H5Tget_class(type) != H5T_STRING) throw Error("not strings");
    out = ReadStringData(type, space, [&](hid_t mem, void* buffer) {
      return H5Dread(dset, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
    });
  } catch (const Error&) {
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(dset);
    Fail("cannot read strings from dataset " + name);
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(dset);
  return out;
}

std::string Reader::ReadString(const std::string& name) const {
  const auto values = ReadStrings(name);
  if (values.size() != 1) Fail("dataset " + name + " is not a single string");
  return values[0];
}

bool Reader::HasAttribute(const std::string& object, const std::string& name) const {
  if (object != "/" && !Has(object)) return false;
  return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

hid_t Reader::OpenAttribute(const std::string& object, const std::string& name) const {
  if (!HasAttribute(object, name)) Fail("missing attribute " + object + "@" + name);
  hid_t attr = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) Fail("cannot open attribute " + object + "@" + name);
  return attr;
}

std::vector<std::string> Reader::GetStringsAttribute(const std::string& object,
                                                     const std::string& name) const {
  hid_t attr = OpenAttribute(object, name);
  hid_t type = H5Aget_type(attr);
  hid_t space = H5Aget_space(attr);
  std::vector<std::string> out;
  bool ok = H5Tget_class(type) == H5T_STRING;
  if (ok) {
    try {
      out = ReadStringData(type, space,
                           [&](hid_t mem, void* buffer) { return H5Aread(attr, mem, buffer); });
    } catch (const Error&) {
      ok = false;
    }
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(attr);
  if (!ok) Fail("attribute " + object + "@" + name + " is not a string");
  return out;
}

std::string Reader::GetStringAttribute(const std::string& object, const std::string& name) const {
  const auto values = GetStringsAttribute(object, name);
  if (values.size() != 1) Fail("attribute " + object + "@" + name + " is not a single string");
  return values[0];
}

std::vector<double> Reader::GetDoublesAttribute(const std::string& object,
                                                const std::string& name) const {
  hid_t attr = OpenAttribute(object, name);
  hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  hid_t type = H5Aget_type(attr);
  const H5T_class_t type_class = H5Tget_class(type);
  H5Tclose(type);
  std::vector<double> out(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  const bool ok = (type_class == H5T_INTEGER || type_class == H5T_FLOAT) &&
                  (out.empty() || H5Aread(attr, H5T_NATIVE_DOUBLE, out.data()) >= 0);
  H5Aclose(attr);
  if (!ok) Fail("attribute " + object + "@" + name + " is not numeric");
  return out;
}

double Reader::GetDoubleAttribute(const std::string& object, const std::string& name) const {
  const auto values = GetDoublesAttribute(object, name);
  if (values.size() != 1) Fail("attribute " + object + "@" + name + " is not a single number");
  return values[0];
}

int64_t Reader::GetIntAttribute(const std::string& object, const std::string& name) const {
  hid_t attr = OpenAttribute(object, name);
  hid_t type = H5Aget_type(attr);
  const bool is_int = H5Tget_class(type) == H5T_INTEGER;
  H5Tclose(type);
  int64_t value = 0;
  const bool ok = is_int && H5Aread(attr, H5T_NATIVE_INT64, &value) >= 0;
  H5Aclose(attr);
  if (!ok) Fail("attribute " + object + "@" + name + " is not an integer");
  return value;
}

}  // namespace mtac::h5
