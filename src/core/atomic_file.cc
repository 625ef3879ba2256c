#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace mtac {
namespace {

// fsync of a file or folder; false with errno set on failure.
bool Sync(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: the file system cannot sync
  ::close(fd);
  return ok;
}

}  // namespace

std::filesystem::path TemporaryPathFor(const std::filesystem::path& path) {
  std::filesystem::path temp = path;
  temp += ".tmp";
  return temp;
}

void CommitTemporary(const std::filesystem::path& temp, const std::filesystem::path& path) {
  std::error_code ec;
  if (!Sync(temp, O_RDONLY)) {
    const std::string reason = std::strerror(errno);
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": cannot sync " + temp.string() + " to disk (" + reason + ")");
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": cannot rename " + temp.string() + " onto it (" + reason + ")");
  }
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  Sync(folder, O_RDONLY | O_DIRECTORY);  // the rename is done; a folder that cannot sync is fine
}

void WriteFileAtomic(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
      throw Error(path.string() + ": cannot create folder " + path.parent_path().string() + " (" +
                  ec.message() + ")");
  }
  const std::filesystem::path temp = TemporaryPathFor(path);
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      throw Error(path.string() + ": cannot write file");
    }
  }
  CommitTemporary(temp, path);
}

}  // namespace mtac
