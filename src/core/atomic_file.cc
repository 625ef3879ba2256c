#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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
  // A stale PATH.tmp of a killed run is simply overwritten (O_TRUNC): nothing else writes there
  // while this process holds PATH's lock (core/output_lock.h).
  const std::filesystem::path temp = TemporaryPathFor(path);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw Error(path.string() + ": cannot create " + temp.string() + " (" + std::strerror(errno) +
                ")");
  const char* data = text.data();
  size_t left = text.size();
  int error = 0;
  while (left > 0 && error == 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) {
      data += n;
      left -= static_cast<size_t>(n);
    }
  }
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": cannot write " + temp.string() + " (" + std::strerror(error) +
                "); the previous file, if any, is unchanged");
  }
  CommitTemporary(temp, path);
}

}  // namespace mtac
