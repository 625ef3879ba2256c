#include "core/hdf5_concatenate.h"

#include <algorithm>

#include "core/error.h"

namespace mtac::h5 {
namespace {

template <class T>
void Concatenate(const std::vector<const Reader*>& parts, const std::string& name, Writer& out) {
  Array<T> all = parts[0]->ReadArray<T>(name);
  if (all.dims.empty()) {
    out.WriteArray(name, all.data.data(), {});
    return;
  }
  for (size_t p = 1; p < parts.size(); ++p) {
    const Array<T> a = parts[p]->ReadArray<T>(name);
    if (a.dims.size() != all.dims.size() ||
        !std::equal(a.dims.begin() + 1, a.dims.end(), all.dims.begin() + 1))
      throw Error(parts[p]->path().string() + ": " + name + ": its shape differs from that in " +
                  parts[0]->path().string());
    all.data.insert(all.data.end(), a.data.begin(), a.data.end());
    all.dims[0] += a.dims[0];
  }
  out.WriteArray(name, all.data.data(), all.dims);
}

}  // namespace

void ConcatenateDataset(const std::vector<const Reader*>& parts, const std::string& name,
                        Writer& out) {
  ThrowUnless(!parts.empty(), "ConcatenateDataset: no parts");
  const std::string type = parts[0]->ElementType(name);
  for (const Reader* p : parts)
    if (p->ElementType(name) != type)
      throw Error(p->path().string() + ": " + name + ": its type differs from that in " +
                  parts[0]->path().string());
  if (type == "float")
    Concatenate<float>(parts, name, out);
  else if (type == "double")
    Concatenate<double>(parts, name, out);
  else if (type == "int8")
    Concatenate<int8_t>(parts, name, out);
  else if (type == "uint8")
    Concatenate<uint8_t>(parts, name, out);
  else if (type == "int32")
    Concatenate<int32_t>(parts, name, out);
  else if (type == "int64")
    Concatenate<int64_t>(parts, name, out);
  else if (type == "uint64")
    Concatenate<uint64_t>(parts, name, out);
  else
    throw Error(parts[0]->path().string() + ": " + name + ": not a numeric dataset");
}

void ConcatenateDatasets(const std::vector<const Reader*>& parts, const std::string& group,
                         Writer& out) {
  ThrowUnless(!parts.empty(), "ConcatenateDatasets: no parts");
  for (const std::string& name : parts[0]->ListDatasets(group))
    ConcatenateDataset(parts, name, out);
}

}  // namespace mtac::h5
