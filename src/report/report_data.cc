#include "report/report_data.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "eval/cell_key.h"

namespace mtac::report {
namespace {

double Mean(double sum, int64_t count) {
  return count > 0 ? sum / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN();
}

// Reads /trials/NAME and checks it has `rows` entries.
class TrialReader {
 public:
  explicit TrialReader(const h5::Reader& reader) : reader_(reader) {}

  template <class T>
  std::vector<T> Numbers(const std::string& name) {
    const std::string path = "/trials/" + name;
    const auto array = reader_.ReadArray<T>(path);
    Check(path, array.dims.size() == 1 ? array.size() : ~size_t{0}, array.dims.size());
    return array.data;
  }
  std::vector<std::string> Strings(const std::string& name) {
    const std::string path = "/trials/" + name;
    auto values = reader_.ReadStrings(path);
    Check(path, values.size(), 1);
    return values;
  }
  size_t rows() const { return rows_; }

 private:
  void Check(const std::string& path, size_t size, size_t rank) {
    if (rank != 1)
      throw Error(reader_.path().string() + ": dataset " + path + " is not one-dimensional");
    if (first_.empty()) {
      first_ = path;
      rows_ = size;
    } else if (size != rows_) {
      throw Error(reader_.path().string() + ": dataset " + path + " has " + std::to_string(size) +
                  " rows, expected " + std::to_string(rows_) + " (as " + first_ + ")");
    }
  }
  const h5::Reader& reader_;
  std::string first_;
  size_t rows_ = 0;
};

// Reads /rollouts/NAME of shape (S) or (S, columns).
template <class T>
std::vector<T> ReadSamples(const h5::Reader& reader, const std::string& name, size_t samples,
                           size_t columns) {
  const std::string path = "/rollouts/" + name;
  const auto array = reader.ReadArray<T>(path);
  const bool ok =
      columns == 0 ? array.dims.size() == 1 && array.dims[0] == samples
                   : array.dims.size() == 2 && array.dims[0] == samples && array.dims[1] == columns;
  if (!ok) {
    std::string dims;
    for (size_t i = 0; i < array.dims.size(); ++i)
      dims += (i ? " x " : "") + std::to_string(array.dims[i]);
    throw Error(reader.path().string() + ": dataset " + path + " has shape (" + dims +
                "), expected (" + std::to_string(samples) +
                (columns ? " x " + std::to_string(columns) : std::string()) + ")");
  }
  return array.data;
}

}  // namespace

Evaluation ReadEvaluation(const std::filesystem::path& path) {
  const h5::Reader reader =
      h5::Reader::OpenArtifact(path, kReportInputSchema, kReportInputSchemaVersion);
  RequireComplete(reader, "re-run evaluate");
  const std::string file = path.string();
  Evaluation e;
  e.path = path;
  e.provenance = ReadProvenance(reader);
  e.name = reader.GetStringAttribute("/", "name");

  const auto names = reader.ReadStrings("/policies/name");
  const auto labels = reader.ReadStrings("/policies/label");
  const auto patterns = reader.ReadStrings("/policies/file_pattern");
  if (labels.size() != names.size() || patterns.size() != names.size())
    throw Error(file +
                ": /policies/name, /policies/label and /policies/file_pattern differ in "
                "length (" +
                std::to_string(names.size()) + ", " + std::to_string(labels.size()) + ", " +
                std::to_string(patterns.size()) + ")");
  for (size_t p = 0; p < names.size(); ++p)
    e.policies.push_back({names[p], labels[p], patterns[p]});

  TrialReader tr(reader);
  EvalTrials& t = e.trials;
  t.policy = tr.Numbers<int32_t>("policy");
  t.terrain_type = tr.Strings("terrain_type");
  t.difficulty_scale = tr.Numbers<double>("difficulty_scale");
  t.velocity_mps = tr.Numbers<double>("velocity_mps");
  t.trial = tr.Numbers<int32_t>("trial");
  t.course = tr.Numbers<int32_t>("course");
  t.course_name = tr.Strings("course_name");
  t.policy_file = tr.Strings("policy_file");
  t.success = tr.Numbers<uint8_t>("success");
  t.outcome = tr.Strings("outcome");
  t.time_to_finish_s = tr.Numbers<double>("time_to_finish_s");
  t.duration_s = tr.Numbers<double>("duration_s");
  t.distance_m = tr.Numbers<double>("distance_m");
  t.mean_abs_vx_error_mps = tr.Numbers<double>("mean_abs_vx_error_mps");
  t.mean_abs_vy_mps = tr.Numbers<double>("mean_abs_vy_mps");
  t.mean_abs_yaw_rate_error_rad_per_s = tr.Numbers<double>("mean_abs_yaw_rate_error_rad_per_s");
  t.mean_lin_vel_error_mps = tr.Numbers<double>("mean_lin_vel_error_mps");
  t.rollout_offset = tr.Numbers<int64_t>("rollout_offset");
  t.rollout_length = tr.Numbers<int64_t>("rollout_length");
  if (t.size() == 0) throw Error(file + ": no trials (/trials/policy is empty)");

  EvalRollouts& r = e.rollouts;
  r.dt_s = reader.GetDoubleAttribute("/rollouts", "dt_s");
  r.joint_names = reader.GetStringsAttribute("/rollouts", "joint_names");
  r.terrain_family_names = reader.GetStringsAttribute("/rollouts", "terrain_family_names");
  r.expert_names = reader.GetStringsAttribute("/rollouts", "expert_names");
  r.t_s = reader.ReadArray<float>("/rollouts/t_s").data;
  const size_t s = r.t_s.size();
  const size_t j = r.joint_names.size();
  r.v_GB_B = ReadSamples<float>(reader, "v_GB_B", s, 3);
  r.w_GB_B = ReadSamples<float>(reader, "w_GB_B", s, 3);
  r.command = ReadSamples<float>(reader, "command", s, 3);
  r.joint_pos_rad = ReadSamples<float>(reader, "joint_pos_rad", s, j);
  r.joint_target_rad = ReadSamples<float>(reader, "joint_target_rad", s, j);
  // Stored as int8; read through HDF5's integer conversion.
  r.active_expert = ReadSamples<int32_t>(reader, "active_expert", s, 0);
  r.terrain_family = ReadSamples<int32_t>(reader, "terrain_family", s, 0);

  for (size_t i = 0; i < t.size(); ++i) {
    const std::string row = file + ": /trials row " + std::to_string(i) + ": ";
    if (t.policy[i] < 0 || static_cast<size_t>(t.policy[i]) >= e.policies.size())
      throw Error(row + "policy " + std::to_string(t.policy[i]) + " is not an index into the " +
                  std::to_string(e.policies.size()) + " entries of /policies");
    if (t.rollout_offset[i] < 0 || t.rollout_length[i] < 0 ||
        static_cast<uint64_t>(t.rollout_offset[i] + t.rollout_length[i]) > s)
      throw Error(row + "rollout_offset " + std::to_string(t.rollout_offset[i]) +
                  " + rollout_length " + std::to_string(t.rollout_length[i]) + " exceeds the " +
                  std::to_string(s) + " samples of /rollouts");
  }
  for (size_t k = 0; k < s; ++k) {
    const int32_t expert = r.active_expert[k];
    const int32_t family = r.terrain_family[k];
    if (expert < -1 || expert >= static_cast<int32_t>(r.expert_names.size()))
      throw Error(file + ": /rollouts/active_expert[" + std::to_string(k) +
                  "] = " + std::to_string(expert) + " is not an index into /rollouts@expert_names");
    if (family < -1 || family >= static_cast<int32_t>(r.terrain_family_names.size()))
      throw Error(file + ": /rollouts/terrain_family[" + std::to_string(k) + "] = " +
                  std::to_string(family) + " is not an index into /rollouts@terrain_family_names");
  }
  return e;
}

std::vector<Cell> GroupCells(const Evaluation& e) {
  const EvalTrials& t = e.trials;
  std::vector<Cell> cells;
  for (size_t i = 0; i < t.size(); ++i) {
    Cell* cell = nullptr;
    for (Cell& c : cells)
      if (c.policy == t.policy[i] &&
          eval::SameCell(c.terrain_type, c.difficulty_scale, c.velocity_mps, t.terrain_type[i],
                         t.difficulty_scale[i], t.velocity_mps[i]))
        cell = &c;
    if (!cell) {
      cells.push_back({});
      cell = &cells.back();
      cell->policy = t.policy[i];
      cell->terrain_type = t.terrain_type[i];
      cell->difficulty_scale = t.difficulty_scale[i];
      cell->velocity_mps = t.velocity_mps[i];
    }
    cell->rows.push_back(i);
  }
  for (Cell& c : cells) {
    double time_sum = 0.0, distance_sum = 0.0, vx_sum = 0.0, yaw_sum = 0.0;
    int64_t tracked = 0;  // trials with a live step (the others have NaN errors)
    for (size_t i : c.rows) {
      if (t.success[i]) {
        ++c.successes;
        time_sum += t.time_to_finish_s[i];
      }
      if (t.outcome[i] == "fell") ++c.falls;
      if (t.outcome[i] == "stuck") ++c.stuck;
      if (t.outcome[i] == "left_course") ++c.left_course;
      distance_sum += t.distance_m[i];
      if (!std::isnan(t.mean_abs_vx_error_mps[i])) {
        ++tracked;
        vx_sum += t.mean_abs_vx_error_mps[i];
        yaw_sum += t.mean_abs_yaw_rate_error_rad_per_s[i];
      }
    }
    c.interval = eval::WilsonInterval(c.successes, c.trials());
    c.mean_time_to_finish_s = Mean(time_sum, c.successes);
    c.mean_distance_m = Mean(distance_sum, c.trials());
    c.mean_abs_vx_error_mps = Mean(vx_sum, tracked);
    c.mean_abs_yaw_rate_error_rad_per_s = Mean(yaw_sum, tracked);
  }
  return cells;
}

int64_t RepresentativeTrial(const Evaluation& e, int policy, const std::string& terrain_type) {
  const EvalTrials& t = e.trials;
  std::vector<size_t> rows;
  for (size_t i = 0; i < t.size(); ++i)
    if (t.policy[i] == policy && t.terrain_type[i] == terrain_type && t.rollout_length[i] > 0)
      rows.push_back(i);
  if (rows.empty()) return -1;
  // The scale: 1.0 when run, else the largest (NaN, the test map, only when nothing else is).
  double scale = std::numeric_limits<double>::quiet_NaN();
  for (size_t i : rows) {
    const double s = t.difficulty_scale[i];
    if (std::isnan(s)) continue;
    if (std::isnan(scale) || (!eval::SameDifficultyScale(scale, 1.0) &&
                              (eval::SameDifficultyScale(s, 1.0) || s > scale)))
      scale = s;
  }
  int64_t best = -1;
  for (size_t i : rows) {
    if (!eval::SameDifficultyScale(t.difficulty_scale[i], scale)) continue;
    if (best < 0) {
      best = static_cast<int64_t>(i);
      continue;
    }
    const size_t b = static_cast<size_t>(best);
    if (t.velocity_mps[i] < t.velocity_mps[b] ||
        (t.velocity_mps[i] == t.velocity_mps[b] && t.trial[i] < t.trial[b]))
      best = static_cast<int64_t>(i);
  }
  return best;
}

}  // namespace mtac::report
