#include "core/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"

namespace mtac {

OutputLock::OutputLock(const std::filesystem::path& output) {
  std::filesystem::path path = output;
  while (path.has_filename() == false && path.has_parent_path() && path != path.parent_path())
    path = path.parent_path();  // "reports/x/" locks as "reports/x"
  lock_path_ = path;
  lock_path_ += ".lock";
  if (lock_path_.has_parent_path()) {
    // The folders made here only to hold the lock are removed with it when they stay empty (a
    // stage that fails leaves no new folder behind).
    std::error_code ec;
    for (std::filesystem::path p = lock_path_.parent_path();
         !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
      created_folders_.push_back(p);
      if (p == p.parent_path()) break;
    }
    std::filesystem::create_directories(lock_path_.parent_path(), ec);
  }
  // A lock file unlinked by a finishing holder between our open and flock would lock nothing:
  // after taking the lock, check that the name still leads to the file we hold.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw Error(output.string() + ": cannot create the lock file " + lock_path_.string() + " (" +
                  std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char pid[32] = {};
      const ssize_t n = ::pread(fd, pid, sizeof(pid) - 1, 0);
      ::close(fd);
      if (error == EWOULDBLOCK)
        throw Error(output.string() + ": another mtac process" +
                    (n > 0 ? " (pid " + std::string(pid, static_cast<size_t>(n)) + ")" : "") +
                    " is writing it (lock " + lock_path_.string() +
                    "); wait for it to finish or stop it");
      throw Error(output.string() + ": cannot lock " + lock_path_.string() + " (" +
                  std::strerror(error) + ")");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      // The pid is only for a second writer's message: a failure to record it does not matter.
      const std::string pid = std::to_string(::getpid());
      [[maybe_unused]] const bool recorded =
          ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) >= 0;
      fd_ = fd;
      return;
    }
    ::close(fd);  // the file we locked was removed meanwhile: try the new one
  }
  throw Error(output.string() + ": cannot take the lock " + lock_path_.string());
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Unlinked while still held, so that no one can lock the old file; and only if the name still
  // leads to the file held (someone may have removed it and another writer made a new one).
  struct stat held {
  }, named{};
  if (::fstat(fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 &&
      held.st_ino == named.st_ino && held.st_dev == named.st_dev)
    ::unlink(lock_path_.c_str());
  ::close(fd_);
  std::error_code ec;
  for (const std::filesystem::path& folder : created_folders_)  // innermost first
    if (!std::filesystem::remove(folder, ec)) break;            // not empty (or gone): keep it
}

}  // namespace mtac
