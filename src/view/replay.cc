#include "view/replay.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/config.h"
#include "core/error.h"
#include "core/hdf5_file.h"
#include "env/observations.h"
#include "eval/sweep_config.h"
#include "hrl/load_policy_driver.h"
#include "terrain/collision_mesh.h"
#include "terrain/terrain_file.h"

namespace mtac::view {
namespace {

constexpr double kMarginX_m = 2.0;  // terrain shown beyond the start and finish lines
constexpr double kMarginY_m = 1.0;  // and beside the course

std::array<double, 7> PoseOf(const sim::Transform& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

// Row `row` of an (S x columns) dataset read whole.
template <class T>
std::vector<T> Rows(const h5::Reader& reader, const std::string& name, int64_t first, int64_t count,
                    size_t columns) {
  const auto array = reader.ReadArray<T>(name);
  const size_t needed = static_cast<size_t>(first + count) * columns;
  if (array.data.size() < needed)
    throw Error(reader.path().string() + ": " + name + " has " +
                std::to_string(array.data.size() / std::max<size_t>(1, columns)) +
                " rows, fewer than the trial's rollout needs (" + std::to_string(first + count) +
                ")");
  return {array.data.begin() + first * columns, array.data.begin() + needed};
}

}  // namespace

ReplayTerrain TerrainPatch(const terrain::Heightfield& field, const sim::ContactConfig& contact,
                           double x0, double x1, double y0, double y1) {
  const auto index = [&](double v, double origin, int n) {
    const double cell = std::floor((v - origin) / field.cell_size_m);
    return static_cast<int>(std::clamp(cell, 0.0, static_cast<double>(n - 1)));
  };
  const int ix0 = index(x0, field.origin_x_m, field.nx),
            ix1 = index(x1, field.origin_x_m, field.nx);
  const int iy0 = index(y0, field.origin_y_m, field.ny),
            iy1 = index(y1, field.origin_y_m, field.ny);
  ReplayTerrain t;
  t.nx = ix1 - ix0 + 1;
  t.ny = iy1 - iy0 + 1;
  t.cell_size_m = field.cell_size_m;
  t.origin_x_m = field.origin_x_m + ix0 * field.cell_size_m;
  t.origin_y_m = field.origin_y_m + iy0 * field.cell_size_m;
  const bool trimesh = contact.terrain_surface == "trimesh";
  terrain::CollisionMesh mesh;
  if (trimesh) mesh = terrain::BuildCollisionMesh(field, contact.trimesh_slope_threshold, 0.0);
  for (int ix = ix0; ix <= ix1; ++ix)
    for (int iy = iy0; iy <= iy1; ++iy) {
      t.height_m.push_back(field.at(ix, iy));
      t.shift_x.push_back(trimesh ? mesh.shift_x[mesh.index(ix, iy)] : 0);
      t.shift_y.push_back(trimesh ? mesh.shift_y[mesh.index(ix, iy)] : 0);
    }
  return t;
}

std::vector<double> BodyPoses(const sim::RobotModel& model, const Eigen::Vector3d& p_GB_G,
                              const Eigen::Quaterniond& q_GB,
                              const std::vector<double>& joint_pos_rad) {
  std::vector<double> by_joint(model.num_joints, 0.0);
  for (int d = 0; d < model.num_dofs(); ++d) by_joint[model.dof_joint[d]] = joint_pos_rad[d];
  sim::Transform X_GB0 = sim::Transform::Identity();
  X_GB0.linear() = q_GB.normalized().toRotationMatrix();
  X_GB0.translation() = p_GB_G;
  std::vector<double> out;
  for (const sim::Transform& X : sim::CalcBodyPoses(model, X_GB0, by_joint)) {
    const auto pose = PoseOf(X);
    out.insert(out.end(), pose.begin(), pose.end());
  }
  return out;
}

std::vector<ReplayShape> RobotShapes(const sim::RobotModel& model) {
  std::vector<ReplayShape> shapes;
  const auto is_foot_sphere = [&](const sim::CollisionShape& s) {
    for (int f = 0; f < model.num_feet(); ++f) {
      const sim::ContactPoint& cp = model.contact_points[model.feet_point[f]];
      if (cp.body == s.body && (cp.p_BC_B - s.X_BS.translation()).norm() < 1e-9) return true;
    }
    return false;
  };
  for (const sim::CollisionShape& s : model.description.shapes) {
    if (s.kind == sim::CollisionShape::Kind::kSphere && is_foot_sphere(s)) continue;
    shapes.push_back({s.kind == sim::CollisionShape::Kind::kCapsule, s.radius_m, s.length_m,
                      PoseOf(s.X_BS), s.body, -1});
  }
  for (int f = 0; f < model.num_feet(); ++f) {
    const sim::ContactPoint& cp = model.contact_points[model.feet_point[f]];
    sim::Transform X_BS = sim::Transform::Identity();
    X_BS.translation() = cp.p_BC_B;
    shapes.push_back({false, cp.radius_m, 0.0, PoseOf(X_BS), cp.body, f});
  }
  return shapes;
}

int64_t FindTrial(const std::filesystem::path& evaluation, const TrialFilter& filter) {
  const h5::Reader reader = h5::Reader::OpenArtifact(evaluation, "mtac.evaluation", 1);
  const std::vector<std::string> names = reader.ReadStrings("/policies/name");
  const auto policies = reader.ReadArray<int32_t>("/trials/policy").data;
  const std::vector<std::string> types = reader.ReadStrings("/trials/terrain_type");
  const std::vector<std::string> outcomes = reader.ReadStrings("/trials/outcome");
  const auto list = [](const std::vector<std::string>& v) {
    std::vector<std::string> unique;
    for (const auto& x : v)
      if (std::find(unique.begin(), unique.end(), x) == unique.end()) unique.push_back(x);
    std::string s;
    for (const auto& x : unique) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  const auto it = std::find(names.begin(), names.end(), filter.policy);
  if (!filter.policy.empty() && it == names.end())
    throw Error(evaluation.string() + ": no policy named '" + filter.policy + "' (the file has " +
                list(names) + ")");
  if (!filter.terrain_type.empty() &&
      std::find(types.begin(), types.end(), filter.terrain_type) == types.end())
    throw Error(evaluation.string() + ": no trials on terrain type '" + filter.terrain_type +
                "' (the file has " + list(types) + ")");
  const int policy = static_cast<int>(it - names.begin());
  for (size_t i = 0; i < policies.size(); ++i) {
    if (!filter.policy.empty() && policies[i] != policy) continue;
    if (!filter.terrain_type.empty() && types[i] != filter.terrain_type) continue;
    const bool failed = outcomes[i] != "finished";
    if (!filter.outcome.empty() &&
        !(filter.outcome == "failed" ? failed : outcomes[i] == filter.outcome))
      continue;
    return static_cast<int64_t>(i);
  }
  throw Error(evaluation.string() + ": no trial of policy '" + filter.policy + "' on '" +
              filter.terrain_type + "' with outcome '" + filter.outcome +
              "' (outcomes in the file: " + list(outcomes) + ")");
}

Replay ReadEvaluationReplay(const std::filesystem::path& evaluation, int64_t trial) {
  const h5::Reader reader = h5::Reader::OpenArtifact(evaluation, "mtac.evaluation", 1);
  const std::string file = evaluation.string();
  const auto policies = reader.ReadArray<int32_t>("/trials/policy").data;
  const int64_t num_trials = static_cast<int64_t>(policies.size());
  if (trial < 0 || trial >= num_trials)
    throw Error(file + ": trial " + std::to_string(trial) + " is out of range: the file has " +
                std::to_string(num_trials) + " trials (0 to " + std::to_string(num_trials - 1) +
                ")");
  const auto at = [&](const std::string& name) { return reader.ReadStrings(name).at(trial); };
  const auto number = [&](const std::string& name) {
    return reader.ReadArray<double>(name).data.at(trial);
  };
  const int64_t offset = reader.ReadArray<int64_t>("/trials/rollout_offset").data.at(trial);
  const int64_t length = reader.ReadArray<int64_t>("/trials/rollout_length").data.at(trial);
  if (length < 1)
    throw Error(file + ": trial " + std::to_string(trial) + " has no rollout samples");
  const std::string terrain_type = at("/trials/terrain_type");
  const int course_index = reader.ReadArray<int32_t>("/trials/course").data.at(trial);

  const auto config = config::LoadStoredConfig<eval::SweepConfig>(
      reader.GetStringAttribute("/", "config_yaml"), file + ": config_yaml");
  const std::string policy_file = at("/trials/policy_file");
  const auto driver = hrl::LoadPolicyDriver(policy_file, 1);
  sim::SimConfig sim = driver->low_level_config().sim;
  if (config.trial.terrain_surface != "policy")
    sim.contact.terrain_surface = config.trial.terrain_surface;
  const sim::RobotModel model = sim::LoadRobotModel(sim);
  const std::string terrain_file =
      terrain_type == "test_map" ? config.test_map.terrain_file : config.rows.terrain_file;
  const terrain::TerrainMap map = terrain::ReadTerrainFile(terrain_file);
  if (course_index < 0 || course_index >= static_cast<int>(map.courses.size()))
    throw Error(file + ": trial " + std::to_string(trial) + " runs course " +
                std::to_string(course_index) + ", which " + terrain_file + " does not have");
  const terrain::Course& course = map.courses[course_index];

  Replay r;
  const std::string label = reader.ReadStrings("/policies/label").at(policies[trial]);
  char cell[256];
  std::snprintf(cell, sizeof(cell), "%s on %s (course %s), %.2f m/s, trial %lld", label.c_str(),
                terrain_type.c_str(), course.name.c_str(), number("/trials/velocity_mps"),
                static_cast<long long>(trial));
  r.title = cell;
  r.outcome = at("/trials/outcome");
  r.dt_s = reader.GetDoubleAttribute("/rollouts", "dt_s");
  r.num_frames = static_cast<int>(length);
  for (const auto& body : model.description.bodies) r.body_names.push_back(body.name);
  r.foot_names = reader.GetStringsAttribute("/rollouts", "foot_names");
  r.expert_names = reader.GetStringsAttribute("/rollouts", "expert_names");
  r.shapes = RobotShapes(model);
  const size_t dofs = model.num_dofs(), feet = model.num_feet();
  const auto p = Rows<float>(reader, "/rollouts/p_GB_G", offset, length, 3);
  const auto rpy = Rows<float>(reader, "/rollouts/rpy_GB_rad", offset, length, 3);
  const auto q = Rows<float>(reader, "/rollouts/joint_pos_rad", offset, length, dofs);
  r.foot_contact = Rows<uint8_t>(reader, "/rollouts/foot_contact", offset, length, feet);
  r.command = Rows<float>(reader, "/rollouts/command", offset, length, 3);
  r.v_GB_B = Rows<float>(reader, "/rollouts/v_GB_B", offset, length, 3);
  r.active_expert = Rows<int8_t>(reader, "/rollouts/active_expert", offset, length, 1);
  std::vector<double> joints(dofs);
  // A perceptive policy's scan: what it saw of the terrain, frame by frame.
  const env::ObservationConfig& observations = driver->low_level_config().env.observations;
  r.scan_points = observations.num_height_points();  // 0 when blind
  std::vector<double> h(r.scan_points), xy(2 * r.scan_points);
  for (int64_t s = 0; s < length; ++s) {
    // rpy as the rollouts store it: R = Rz(yaw) Ry(pitch) Rx(roll).
    const Eigen::Quaterniond q_GB = Eigen::AngleAxisd(rpy[3 * s + 2], Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(rpy[3 * s + 1], Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(rpy[3 * s + 0], Eigen::Vector3d::UnitX());
    for (size_t k = 0; k < dofs; ++k) joints[k] = q[s * dofs + k];
    for (double v :
         BodyPoses(model, Eigen::Vector3d(p[3 * s], p[3 * s + 1], p[3 * s + 2]), q_GB, joints))
      r.X_GB.push_back(static_cast<float>(v));
    if (r.scan_points == 0) continue;
    env::MeasureHeights(observations, map.heightfield,
                        Eigen::Vector3d(p[3 * s], p[3 * s + 1], p[3 * s + 2]),
                        q_GB.toRotationMatrix(), h, xy);
    for (int k = 0; k < r.scan_points; ++k)
      r.scan_G.insert(r.scan_G.end(),
                      {static_cast<float>(xy[2 * k]), static_cast<float>(xy[2 * k + 1]),
                       static_cast<float>(h[k])});
  }
  r.start_x_m = course.start_x_m;
  r.finish_x_m = course.finish_x_m;
  r.y_min_m = course.y_min_m;
  r.y_max_m = course.y_max_m;
  r.terrain = TerrainPatch(map.heightfield, sim.contact, course.start_x_m - kMarginX_m,
                           course.finish_x_m + kMarginX_m, course.y_min_m - kMarginY_m,
                           course.y_max_m + kMarginY_m);
  return r;
}

}  // namespace mtac::view
