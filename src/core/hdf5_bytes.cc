#include "core/hdf5_bytes.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace mtac::h5 {
namespace {

// A name of this process's own in the temporary folder.
std::filesystem::path TempPath() {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         ("mtac_bytes_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".h5");
}

}  // namespace

std::string FileBytes(const std::function<void(Writer&)>& write) {
  const std::filesystem::path path = TempPath();
  std::string bytes;
  try {
    {
      Writer writer(path);
      write(writer);
      writer.Commit();
    }
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    ThrowUnless(!in.bad(), path.string() + ": cannot read back the file just written");
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    throw;
  }
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  return bytes;
}

OpenedBytes::OpenedBytes(const std::vector<std::string>& files) {
  try {
    for (const std::string& bytes : files) {
      paths_.push_back(TempPath());
      std::ofstream out(paths_.back(), std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      out.close();
      ThrowUnless(out.good(), paths_.back().string() + ": cannot write a received file");
      readers_.push_back(std::make_unique<Reader>(paths_.back()));
      views_.push_back(readers_.back().get());
    }
  } catch (...) {
    readers_.clear();
    std::error_code ignored;
    for (const auto& p : paths_) std::filesystem::remove(p, ignored);
    throw;
  }
}

OpenedBytes::~OpenedBytes() {
  readers_.clear();  // closed before they go
  std::error_code ignored;
  for (const auto& p : paths_) std::filesystem::remove(p, ignored);
}

}  // namespace mtac::h5
