#pragma once
// A per-iteration training log: named columns of doubles, stored in a policy file as /log/NAME
// datasets of shape (num_iterations) and mirrored to CSV.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/hdf5_file.h"

namespace mtac::rl {

class TrainingLog {
 public:
  TrainingLog() = default;
  explicit TrainingLog(std::vector<std::string> columns)
      : columns_(std::move(columns)), data_(columns_.size()) {}

  // Appends one row; `values` has one value per column.
  void Append(const std::vector<double>& values);
  // Drops rows beyond `num_rows` (resume from an earlier checkpoint).
  void Truncate(size_t num_rows);
  size_t num_rows() const { return data_.empty() ? 0 : data_[0].size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  // The column named `name`; throws mtac::Error when absent.
  const std::vector<double>& column(const std::string& name) const;

  void Write(h5::Writer& writer, const std::string& group) const;
  // Reads the columns this log was made with from `group`; a missing column is an error unless
  // `added_later` says it is one of a later version (a log from before it: filled with NaN).
  void Read(const h5::Reader& reader, const std::string& group,
            const std::function<bool(const std::string&)>& added_later = nullptr);
  // Writes the log as CSV atomically (PATH.tmp, then rename).
  void WriteCsv(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;  // data_[column][row]
};

}  // namespace mtac::rl
