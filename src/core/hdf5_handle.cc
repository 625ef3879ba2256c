#include "core/hdf5_handle.h"

#include <algorithm>
#include <cctype>

namespace mtac::h5 {

void PrepareHdf5() {
  H5dont_atexit();
  SilenceHdf5();
}

void SilenceHdf5() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

Handle StringType() {
  Handle t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

Handle FixedStringType(size_t width) {
  Handle t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), width);
  return t;
}

Handle Dataspace(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return Handle(H5Screate(H5S_SCALAR));
  return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
}

Handle IntermediateGroups() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

Handle ChecksummedFileAccess() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  return fapl;
}

Handle CompactAttributesFileCreation() {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_attr_phase_change(fcpl.get(), 65535, 0);
  return fcpl;
}

Handle DatasetCreation(const std::vector<hsize_t>& dims, hsize_t count, bool compress) {
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  if (dims.empty()) {
    H5Pset_layout(dcpl.get(), H5D_COMPACT);
  } else if (count > 0) {
    H5Pset_chunk(dcpl.get(), static_cast<int>(dims.size()), dims.data());
    if (compress) {
      H5Pset_shuffle(dcpl.get());
      H5Pset_deflate(dcpl.get(), 4);
    }
    H5Pset_fletcher32(dcpl.get());  // last, so that it checks the stored (compressed) bytes
  }
  return dcpl;
}

namespace {

herr_t FindChecksum(unsigned, const H5E_error2_t* error, void* found) {
  std::string text = error->desc ? error->desc : "";
  char minor[128] = "";
  if (H5Eget_msg(error->min_num, nullptr, minor, sizeof(minor)) > 0) text += minor;
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (text.find("checksum") != std::string::npos) *static_cast<bool*>(found) = true;
  return 0;
}

// HDF5's file drivers describe a failed system call as "... errno = 28, error message = 'No space
// left on device' ...".
herr_t FindSystemError(unsigned, const H5E_error2_t* error, void* found) {
  const std::string desc = error->desc ? error->desc : "";
  const std::string key = "error message = '";
  const size_t at = desc.find(key);
  auto& text = *static_cast<std::string*>(found);
  if (at != std::string::npos && text.empty()) {
    const size_t end = desc.find('\'', at + key.size());
    text = desc.substr(at + key.size(), end == std::string::npos ? end : end - at - key.size());
  }
  return 0;
}

}  // namespace

std::string LastSystemError() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, FindSystemError, &text);
  return text;
}

bool LastFailureWasChecksum() {
  bool checksum = false;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, FindChecksum, &checksum);
  H5Eclear2(H5E_DEFAULT);
  return checksum;
}

std::string LastFailureHint() {
  const std::string system = LastSystemError();
  if (LastFailureWasChecksum()) return kChecksumHint;
  return system.empty() ? "truncated or corrupt?" : system;
}

}  // namespace mtac::h5
