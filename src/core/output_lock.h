#pragma once
// One writer per output: a stage holds an advisory lock (flock) on "PATH.lock" beside its output
// from before it decides what to do until it has written, so that a second mtac writing the same
// PATH fails at once with a clear message instead of racing the first. The lock goes with the
// process (a killed run leaves at most an unlocked PATH.lock, which the next run takes over);
// the lock file is removed when the lock is released, and so are the folders made for it if they
// are still empty.

#include <filesystem>
#include <vector>

namespace mtac {

class OutputLock {
 public:
  // Takes the lock on `output` (a file or a report folder), creating its parent folder. Throws
  // mtac::Error naming the output and the other process's id when it is held.
  explicit OutputLock(const std::filesystem::path& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path lock_path_;
  std::vector<std::filesystem::path> created_folders_;  // innermost first
  int fd_ = -1;
};

}  // namespace mtac
