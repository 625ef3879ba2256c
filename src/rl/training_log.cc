#include "rl/training_log.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mtac::rl {

void TrainingLog::Append(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw Error("training log: row has the wrong number of values");
  for (size_t c = 0; c < values.size(); ++c) data_[c].push_back(values[c]);
}

void TrainingLog::Truncate(size_t num_rows) {
  for (auto& column : data_)
    if (column.size() > num_rows) column.resize(num_rows);
}

const std::vector<double>& TrainingLog::column(const std::string& name) const {
  for (size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c] == name) return data_[c];
  throw Error("training log: no column '" + name + "'");
}

void TrainingLog::Write(h5::Writer& writer, const std::string& group) const {
  writer.CreateGroup(group);
  for (size_t c = 0; c < columns_.size(); ++c)
    writer.WriteArray(group + "/" + columns_[c], data_[c]);
}

void TrainingLog::Read(const h5::Reader& reader, const std::string& group,
                       const std::function<bool(const std::string&)>& added_later) {
  for (size_t c = 0; c < columns_.size(); ++c) {
    const std::string name = group + "/" + columns_[c];
    if (c > 0 && added_later && added_later(columns_[c]) && !reader.Has(name)) {
      data_[c].assign(data_[0].size(), std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    data_[c] = reader.ReadArray<double>(name).data;
  }
  for (size_t c = 1; c < columns_.size(); ++c)
    if (data_[c].size() != data_[0].size())
      throw Error(reader.path().string() + ": " + group + "/" + columns_[c] + ": expected " +
                  std::to_string(data_[0].size()) + " rows like " + columns_[0]);
}

void TrainingLog::WriteCsv(const std::filesystem::path& path) const {
  std::ostringstream out;
  for (size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c];
  out << "\n";
  char buffer[32];
  for (size_t r = 0; r < num_rows(); ++r) {
    for (size_t c = 0; c < columns_.size(); ++c) {
      std::snprintf(buffer, sizeof(buffer), "%.9g", data_[c][r]);
      out << (c ? "," : "") << buffer;
    }
    out << "\n";
  }
  WriteFileAtomic(path, out.str());
}

}  // namespace mtac::rl
