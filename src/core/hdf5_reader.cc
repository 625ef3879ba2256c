// h5::Reader (core/hdf5_file.h).

#include <algorithm>

#include "core/error.h"
#include "core/hdf5_file.h"

namespace mtac::h5 {
namespace {

// Reads strings from a dataset or attribute of a string type (variable or fixed length); `read`
// reads into a buffer of the given memory type. Throws mtac::Error with LastFailureHint() when the
// read fails (taken at once: closing the memory type would clear HDF5's error stack).
template <class ReadFn>
std::vector<std::string> ReadStringData(hid_t stored_type, hid_t space, ReadFn read) {
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<std::string> out;
  if (n <= 0) return out;
  out.reserve(static_cast<size_t>(n));
  if (H5Tis_variable_str(stored_type) > 0) {
    std::vector<char*> buffer(static_cast<size_t>(n), nullptr);
    const Handle mem = StringType();
    if (read(mem.get(), buffer.data()) < 0) throw Error(LastFailureHint());
    for (char* s : buffer) out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(mem.get(), space, H5P_DEFAULT, buffer.data());
  } else {
    const size_t width = H5Tget_size(stored_type);
    std::vector<char> buffer(static_cast<size_t>(n) * width + 1, '\0');
    const Handle mem = FixedStringType(width);
    H5Tset_cset(mem.get(), H5Tget_cset(stored_type));  // HDF5 converts no character set
    if (read(mem.get(), buffer.data()) < 0) throw Error(LastFailureHint());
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

Reader::Reader(std::filesystem::path path) : path_(std::move(path)) {
  SilenceHdf5();
  if (!std::filesystem::exists(path_)) Fail("file not found");
  if (H5Fis_hdf5(path_.c_str()) <= 0) Fail("not an HDF5 file");
  file_ = Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_.valid()) Fail("cannot open HDF5 file (" + LastFailureHint() + ")");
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

void Reader::Fail(const std::string& what) const { throw Error(path_.string() + ": " + what); }

bool Reader::Has(const std::string& name) const {
  // Check each link along the path, as H5Lexists requires.
  size_t pos = 0;
  while (true) {
    pos = name.find('/', pos + 1);
    const std::string prefix = name.substr(0, pos);
    if (!prefix.empty() && prefix != "/") {
      const htri_t exists = H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT);
      // Negative also when a parent is not a group: only a bad checksum is an error.
      if (exists < 0 && LastFailureWasChecksum())
        Fail("cannot look up " + prefix + " (" + kChecksumHint + ")");
      if (exists <= 0) return false;
    }
    if (pos == std::string::npos) return true;
  }
}

Handle Reader::OpenDataset(const std::string& name) const {
  if (!Has(name)) Fail("missing dataset " + name);
  Handle dset(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  if (!dset.valid()) Fail("cannot open dataset " + name + " (" + LastFailureHint() + ")");
  return dset;
}

std::vector<std::string> Reader::ListDatasets(const std::string& group) const {
  if (!Has(group)) Fail("missing group " + group);
  struct Visit {
    std::string prefix;
    std::vector<std::string> names;
  } visit{group == "/" ? "/" : group + "/", {}};
  const auto callback = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    auto* v = static_cast<Visit*>(data);
    if (info->type == H5O_TYPE_DATASET) v->names.push_back(v->prefix + name);
    return 0;
  };
  if (H5Ovisit_by_name2(file_.get(), group.c_str(), H5_INDEX_NAME, H5_ITER_INC, callback, &visit,
                        H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    Fail("cannot list the datasets of " + group + " (" + LastFailureHint() + ")");
  return visit.names;
}

std::string Reader::ElementType(const std::string& name) const {
  const Handle dset = OpenDataset(name);
  const Handle type(H5Dget_type(dset.get()));
  const size_t size = H5Tget_size(type.get());
  switch (H5Tget_class(type.get())) {
    case H5T_FLOAT:
      return size == 4 ? "float" : size == 8 ? "double" : "";
    case H5T_INTEGER: {
      const bool is_signed = H5Tget_sign(type.get()) == H5T_SGN_2;
      if (size == 1) return is_signed ? "int8" : "uint8";
      if (size == 4 && is_signed) return "int32";
      if (size == 8) return is_signed ? "int64" : "uint64";
      return "";
    }
    default:
      return "";
  }
}

template <class T>
Array<T> Reader::ReadArray(const std::string& name) const {
  const Handle dset = OpenDataset(name);
  Array<T> out;
  hssize_t n = 0;
  {
    const Handle space(H5Dget_space(dset.get()));
    const int rank = H5Sget_simple_extent_ndims(space.get());
    out.dims.resize(static_cast<size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), out.dims.data(), nullptr);
    n = H5Sget_simple_extent_npoints(space.get());
  }
  const Handle type(H5Dget_type(dset.get()));
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT)
    Fail("dataset " + name + " is not numeric");
  out.data.resize(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  const herr_t status = out.data.empty() ? 0
                                         : H5Dread(dset.get(), NativeType<T>(), H5S_ALL, H5S_ALL,
                                                   H5P_DEFAULT, out.data.data());
  if (status < 0) Fail("cannot read dataset " + name + " (" + LastFailureHint() + ")");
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
  const Handle dset = OpenDataset(name);
  const Handle type(H5Dget_type(dset.get()));
  const Handle space(H5Dget_space(dset.get()));
  try {
    if (H5Tget_class(type.get()) != H5T_STRING) throw Error("not strings");
    return ReadStringData(type.get(), space.get(), [&](hid_t mem, void* buffer) {
      return H5Dread(dset.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
    });
  } catch (const Error& e) {
    Fail("cannot read strings from dataset " + name + " (" + e.what() + ")");
  }
}

std::string Reader::ReadString(const std::string& name) const {
  const auto values = ReadStrings(name);
  if (values.size() != 1) Fail("dataset " + name + " is not a single string");
  return values[0];
}

bool Reader::HasAttribute(const std::string& object, const std::string& name) const {
  if (object != "/" && !Has(object)) return false;
  const htri_t exists = H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT);
  if (exists < 0 && LastFailureWasChecksum())
    Fail("cannot look up attribute " + object + "@" + name + " (" + kChecksumHint + ")");
  return exists > 0;
}

Handle Reader::OpenAttribute(const std::string& object, const std::string& name) const {
  if (!HasAttribute(object, name)) Fail("missing attribute " + object + "@" + name);
  Handle attr(H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid())
    Fail("cannot open attribute " + object + "@" + name + " (" + LastFailureHint() + ")");
  return attr;
}

std::vector<std::string> Reader::GetStringsAttribute(const std::string& object,
                                                     const std::string& name) const {
  const Handle attr = OpenAttribute(object, name);
  const Handle type(H5Aget_type(attr.get()));
  const Handle space(H5Aget_space(attr.get()));
  if (H5Tget_class(type.get()) == H5T_STRING) {
    try {
      return ReadStringData(type.get(), space.get(), [&](hid_t mem, void* buffer) {
        return H5Aread(attr.get(), mem, buffer);
      });
    } catch (const Error&) {
    }
  }
  Fail("attribute " + object + "@" + name + " is not a string");
}

std::string Reader::GetStringAttribute(const std::string& object, const std::string& name) const {
  const auto values = GetStringsAttribute(object, name);
  if (values.size() != 1) Fail("attribute " + object + "@" + name + " is not a single string");
  return values[0];
}

std::vector<double> Reader::GetDoublesAttribute(const std::string& object,
                                                const std::string& name) const {
  const Handle attr = OpenAttribute(object, name);
  hssize_t n = 0;
  {
    const Handle space(H5Aget_space(attr.get()));
    n = H5Sget_simple_extent_npoints(space.get());
  }
  const Handle type(H5Aget_type(attr.get()));
  const H5T_class_t type_class = H5Tget_class(type.get());
  std::vector<double> out(static_cast<size_t>(std::max<hssize_t>(n, 0)));
  const bool ok = (type_class == H5T_INTEGER || type_class == H5T_FLOAT) &&
                  (out.empty() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data()) >= 0);
  if (!ok) Fail("attribute " + object + "@" + name + " is not numeric");
  return out;
}

double Reader::GetDoubleAttribute(const std::string& object, const std::string& name) const {
  const auto values = GetDoublesAttribute(object, name);
  if (values.size() != 1) Fail("attribute " + object + "@" + name + " is not a single number");
  return values[0];
}

int64_t Reader::GetIntAttribute(const std::string& object, const std::string& name) const {
  const Handle attr = OpenAttribute(object, name);
  const Handle type(H5Aget_type(attr.get()));
  int64_t value = 0;
  const bool ok =
      H5Tget_class(type.get()) == H5T_INTEGER && H5Aread(attr.get(), H5T_NATIVE_INT64, &value) >= 0;
  if (!ok) Fail("attribute " + object + "@" + name + " is not an integer");
  return value;
}

}  // namespace mtac::h5
