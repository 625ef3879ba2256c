#pragma once
// Writing a file so that its final name only ever names a complete file: everything is written to
// PATH.tmp beside it, flushed to disk (fsync), and renamed onto PATH; the folder is then synced
// too, so that after a crash PATH is either the old file or the new one. A failure removes
// PATH.tmp and leaves PATH as it was. Every artifact writer (HDF5, CSV, Markdown, PNG) goes
// through here.

#include <filesystem>
#include <string>

namespace mtac {

// PATH.tmp, where a file for `path` is written before CommitTemporary.
std::filesystem::path TemporaryPathFor(const std::filesystem::path& path);

// Syncs the finished `temp` to disk and renames it onto `path`, then syncs the folder. On failure
// removes `temp` and throws mtac::Error naming `path`.
void CommitTemporary(const std::filesystem::path& temp, const std::filesystem::path& path);

// Writes `text` to `path` as above, creating its folder. Throws mtac::Error naming the file.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& text);

}  // namespace mtac
