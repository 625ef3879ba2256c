// LocomotionEnv::SaveState and LoadState: every per-robot value that the next step reads, as
// (num_envs x k) datasets under one group, so a resumed run is bit-identical to an uninterrupted
// one. Simulator data (generalized coordinates, PD targets, contact caches) is saved with it.

#include <algorithm>
#include <type_traits>

#include "core/error.h"
#include "core/hdf5_concatenate.h"
#include "core/rng_io.h"
#include "env/locomotion_env.h"

namespace mtac::env {
namespace {

// Packs `width` doubles per robot into one (num x width) dataset.
template <class F>
void PutRows(h5::Writer& w, const std::string& name, int num, int width, F get) {
  std::vector<double> data(static_cast<size_t>(num) * width);
  for (int i = 0; i < num; ++i) get(i, data.data() + static_cast<size_t>(i) * width);
  w.WriteArray(name, data.data(), {static_cast<hsize_t>(num), static_cast<hsize_t>(width)});
}

// The robots a load fills: rows [first, first + count) of a saved state of `total` robots (a
// block of a data-parallel run reads its rows from the state of the whole batch).
struct Block {
  int first = 0;
  int count = 0;
  int total = 0;
};

template <class F>
void GetRows(const h5::Reader& r, const std::string& name, const Block& b, int width, F set) {
  const h5::Array<double> a = r.ReadArray<double>(name);
  if (a.dims.size() != 2 || a.dims[0] != static_cast<hsize_t>(b.total) ||
      a.dims[1] != static_cast<hsize_t>(width))
    throw Error(r.path().string() + ": " + name + ": expected shape [" + std::to_string(b.total) +
                ", " + std::to_string(width) + "] for this environment");
  for (int i = 0; i < b.count; ++i)
    set(i, a.data.data() + static_cast<size_t>(b.first + i) * width);
}

// Matrices of varying size per robot: a (num x 2) shape table and their values concatenated.
template <class F>
void PutMatrices(h5::Writer& w, const std::string& name, int num, F get) {
  std::vector<int64_t> shapes;
  std::vector<double> values;
  for (int i = 0; i < num; ++i) {
    const auto& m = get(i);
    shapes.push_back(m.rows());
    shapes.push_back(m.cols());
    for (int r = 0; r < m.rows(); ++r)
      for (int c = 0; c < m.cols(); ++c) values.push_back(m(r, c));
  }
  w.WriteArray(name + "_shape", shapes.data(), {static_cast<hsize_t>(num), 2});
  w.WriteArray(name + "_values", values);
}

template <class F>
void GetMatrices(const h5::Reader& r, const std::string& name, const Block& b, F get) {
  const auto shapes = r.ReadArray<int64_t>(name + "_shape").data;
  const auto values = r.ReadArray<double>(name + "_values").data;
  if (shapes.size() != static_cast<size_t>(b.total) * 2)
    throw Error(r.path().string() + ": " + name + "_shape: expected " + std::to_string(b.total) +
                " robots");
  // Every robot's matrix has the same type and so the same size limits.
  using Matrix = std::remove_reference_t<decltype(get(0))>;
  size_t at = 0;
  for (int i = 0; i < b.first + b.count; ++i) {
    const int64_t rows = shapes[2 * i], cols = shapes[2 * i + 1];
    if (rows < 0 || cols < 0 || rows > Matrix::MaxRowsAtCompileTime ||
        cols > Matrix::MaxColsAtCompileTime || at + rows * cols > values.size())
      throw Error(r.path().string() + ": " + name + "_values: inconsistent with " + name +
                  "_shape");
    if (i < b.first) {  // a robot of another block: skipped
      at += static_cast<size_t>(rows * cols);
      continue;
    }
    auto& m = get(i - b.first);
    m.resize(rows, cols);
    for (int64_t a = 0; a < rows; ++a)
      for (int64_t c = 0; c < cols; ++c) m(a, c) = values[at++];
  }
}

// One value per robot in a (num) dataset of T.
template <class T, class F>
void PutColumn(h5::Writer& w, const std::string& name, int num, F get) {
  std::vector<T> data(static_cast<size_t>(num));
  for (int i = 0; i < num; ++i) data[static_cast<size_t>(i)] = static_cast<T>(get(i));
  w.WriteArray(name, data);
}

template <class T, class F>
void GetColumn(const h5::Reader& r, const std::string& name, const Block& b, F set) {
  const std::vector<T> data = r.ReadArray<T>(name).data;
  if (data.size() != static_cast<size_t>(b.total))
    throw Error(r.path().string() + ": " + name + ": expected " + std::to_string(b.total) +
                " robots");
  for (int i = 0; i < b.count; ++i) set(i, data[static_cast<size_t>(b.first + i)]);
}

template <class T>
void Copy(const std::vector<T>& from, double* to) {
  std::copy(from.begin(), from.end(), to);
}
template <class T>
void Copy(const double* from, std::vector<T>& to) {
  for (size_t k = 0; k < to.size(); ++k) to[k] = static_cast<T>(from[k]);
}

}  // namespace

void LocomotionEnv::SaveState(h5::Writer& w, const std::string& g) const {
  const int n = num_robots_;
  const int nd = num_dofs_;
  const int nf = model_->num_feet();
  const int nb = model_->num_bodies();
  const int nq = model_->nq, nu = model_->nu, nj = model_->num_joints;
  w.WriteScalar(g + "/global_step", static_cast<int64_t>(global_step_));
  w.WriteArray(g + "/observations", observations_.data(),
               {static_cast<hsize_t>(n), static_cast<hsize_t>(observation_size_)});
  w.SetAttribute(g, "layout_version", static_cast<int64_t>(kEnvStateLayoutVersion));
  std::vector<const Rng*> rngs;
  for (const Robot& r : robots_) rngs.push_back(&r.rng);
  WriteRngs(w, g + "/rng", rngs);
  const std::string rb = g + "/robot/";
  PutColumn<int64_t>(w, rb + "level", n, [&](int i) { return robots_[i].level; });
  PutColumn<int64_t>(w, rb + "column", n, [&](int i) { return robots_[i].column; });
  PutRows(w, rb + "origin_G_m", n, 3,
          [&](int i, double* o) { Eigen::Map<Eigen::Vector3d>{o} = robots_[i].origin_G; });
  PutColumn<double>(w, rb + "command/lin_vel_x_mps", n,
                    [&](int i) { return robots_[i].command.lin_vel_x_mps; });
  PutColumn<double>(w, rb + "command/lin_vel_y_mps", n,
                    [&](int i) { return robots_[i].command.lin_vel_y_mps; });
  PutColumn<double>(w, rb + "command/ang_vel_yaw_rad_per_s", n,
                    [&](int i) { return robots_[i].command.ang_vel_yaw_rad_per_s; });
  PutColumn<double>(w, rb + "command/heading_rad", n,
                    [&](int i) { return robots_[i].command.heading_rad; });
  PutColumn<uint8_t>(w, rb + "fixed_command", n, [&](int i) { return robots_[i].fixed_command; });
  PutColumn<int64_t>(w, rb + "episode_step", n, [&](int i) { return robots_[i].episode_step; });
  PutColumn<uint8_t>(w, rb + "fixed_start", n, [&](int i) { return robots_[i].fixed_start; });
  PutColumn<double>(w, rb + "start_yaw_rad", n, [&](int i) { return robots_[i].start_yaw_rad; });
  PutRows(w, g + "/start_p_GB_G", n, 3,
          [&](int i, double* o) { Eigen::Map<Eigen::Vector3d>{o} = robots_[i].start_p_GB_G; });
  PutRows(w, g + "/track_heading", n, 1,
          [&](int i, double* o) { o[0] = robots_[i].track_heading; });
  PutRows(w, g + "/action", n, nd, [&](int i, double* o) { Copy(robots_[i].action, o); });
  PutRows(w, g + "/last_action", n, nd, [&](int i, double* o) { Copy(robots_[i].last_action, o); });
  PutRows(w, g + "/joint_pos_rel", n, nd,
          [&](int i, double* o) { Copy(robots_[i].joint_pos_rel, o); });
  PutRows(w, g + "/joint_vel", n, nd, [&](int i, double* o) { Copy(robots_[i].joint_vel, o); });
  PutRows(w, g + "/last_joint_vel", n, nd,
          [&](int i, double* o) { Copy(robots_[i].last_joint_vel, o); });
  PutRows(w, g + "/torque_Nm", n, nd, [&](int i, double* o) { Copy(robots_[i].torque_Nm, o); });
  PutRows(w, g + "/feet", n, 4 * nf, [&](int i, double* o) {
    const Robot& r = robots_[i];
    for (int f = 0; f < nf; ++f) {
      o[4 * f] = r.foot_contact[f];
      o[4 * f + 1] = r.air_time.last_contact(f);
      o[4 * f + 2] = r.air_time.air_time_s(f);
      o[4 * f + 3] = r.air_time.last_swing_times_s()[f];
    }
  });
  PutRows(w, g + "/episode_terms", n, kNumRewardTerms, [&](int i, double* o) {
    std::copy_n(robots_[i].episode_terms.begin(), kNumRewardTerms, o);
  });
  // Simulator data.
  PutRows(w, g + "/sim/q", n, nq, [&](int i, double* o) { Copy(batch_.data(i).q, o); });
  PutRows(w, g + "/sim/u", n, nu, [&](int i, double* o) { Copy(batch_.data(i).u, o); });
  PutRows(w, g + "/sim/q_initial", n, nq,
          [&](int i, double* o) { Copy(batch_.data(i).q_initial, o); });
  PutRows(w, g + "/sim/u_initial", n, nu,
          [&](int i, double* o) { Copy(batch_.data(i).u_initial, o); });
  PutRows(w, g + "/sim/joint_target_rad", n, nj,
          [&](int i, double* o) { Copy(batch_.data(i).joint_target_rad, o); });
  if (model_->actuator_network) {  // the drives' LSTM states (absent with the PD)
    PutRows(w, g + "/sim/actuator_state", n, nj * sim::ActuatorNetwork::kStateSize,
            [&](int i, double* o) { Copy(batch_.data(i).actuator_state, o); });
    PutRows(w, g + "/sim/joint_torque_Nm", n, nj,
            [&](int i, double* o) { Copy(batch_.data(i).joint_torque_Nm, o); });
  }
  const auto data = [&](int i) -> const sim::RobotData& { return batch_.data(i); };
  PutColumn<double>(w, g + "/sim/friction", n, [&](int i) { return data(i).friction; });
  PutColumn<double>(w, g + "/sim/added_base_mass_kg", n,
                    [&](int i) { return data(i).added_base_mass_kg; });
  PutColumn<double>(w, g + "/sim/time_s", n, [&](int i) { return data(i).time_s; });
  PutColumn<int64_t>(w, g + "/sim/num_steps", n, [&](int i) { return data(i).num_steps; });
  PutColumn<int64_t>(w, g + "/sim/num_cached_points", n,
                     [&](int i) { return data(i).num_cached_points; });
  PutColumn<int64_t>(w, g + "/sim/delassus_age", n, [&](int i) { return data(i).delassus_age; });
  PutColumn<int64_t>(w, g + "/sim/num_touching_points", n,
                     [&](int i) { return data(i).num_touching_points; });
  PutRows(w, g + "/sim/cached_points", n, sim::kMaxContactPoints, [&](int i, double* o) {
    std::copy_n(batch_.data(i).cached_points.begin(), sim::kMaxContactPoints, o);
  });
  PutMatrices(
      w, g + "/sim/delassus", n, [&](int i) -> const auto& { return batch_.data(i).delassus; });
  PutMatrices(
      w, g + "/sim/minv_jt", n, [&](int i) -> const auto& { return batch_.data(i).minv_jt; });
  const int np = model_->num_contact_slots();
  PutRows(w, g + "/sim/was_touching", n, np,
          [&](int i, double* o) { Copy(batch_.data(i).was_touching, o); });
  PutRows(w, g + "/sim/body_contact_force_G", n, 3 * nb, [&](int i, double* o) {
    for (int b = 0; b < nb; ++b)
      Eigen::Map<Eigen::Vector3d>(o + 3 * b) = batch_.data(i).body_contact_force_G[b];
  });
  PutRows(w, g + "/sim/foot_contact_force_G", n, 3 * nf, [&](int i, double* o) {
    for (int f = 0; f < nf; ++f)
      Eigen::Map<Eigen::Vector3d>(o + 3 * f) = batch_.data(i).foot_contact_force_G[f];
  });
  PutRows(w, g + "/sim/p_GF_G", n, 3 * nf, [&](int i, double* o) {
    for (int f = 0; f < nf; ++f) Eigen::Map<Eigen::Vector3d>(o + 3 * f) = batch_.data(i).p_GF_G[f];
  });
}

void LocomotionEnv::LoadState(const h5::Reader& r, const std::string& g) {
  const Block n{first_robot_, num_robots_, config_.num_envs};
  const int nd = num_dofs_;
  const int nf = model_->num_feet();
  const int nb = model_->num_bodies();
  const int nq = model_->nq, nu = model_->nu, nj = model_->num_joints;
  // Layout 1 (files before 2026-12-17) packed these scalars as unnamed matrix columns.
  const bool named =
      r.HasAttribute(g, "layout_version") && r.GetIntAttribute(g, "layout_version") >= 2;
  const auto observations = r.ReadArray<float>(g + "/observations");
  if (observations.size() != static_cast<size_t>(n.total) * observation_size_)
    throw Error(r.path().string() + ": " + g +
                "/observations: size does not match this environment");
  // Simulator first: the added mass selects the Simbody instance and resets the contact cache.
  if (named) {
    GetColumn<double>(r, g + "/sim/added_base_mass_kg", n,
                      [&](int i, double v) { batch_.SetAddedBaseMass(i, v); });
    const auto data = [&](int i) -> sim::RobotData& { return batch_.mutable_data(i); };
    GetColumn<double>(r, g + "/sim/friction", n, [&](int i, double v) { data(i).friction = v; });
    GetColumn<double>(r, g + "/sim/time_s", n, [&](int i, double v) { data(i).time_s = v; });
    GetColumn<int64_t>(r, g + "/sim/num_steps", n,
                       [&](int i, int64_t v) { data(i).num_steps = static_cast<long>(v); });
    GetColumn<int64_t>(r, g + "/sim/num_cached_points", n,
                       [&](int i, int64_t v) { data(i).num_cached_points = static_cast<int>(v); });
    GetColumn<int64_t>(r, g + "/sim/delassus_age", n,
                       [&](int i, int64_t v) { data(i).delassus_age = static_cast<int>(v); });
    GetColumn<int64_t>(r, g + "/sim/num_touching_points", n, [&](int i, int64_t v) {
      data(i).num_touching_points = static_cast<int>(v);
    });
  } else {
    GetRows(r, g + "/sim/scalars", n, 7, [&](int i, const double* v) {
      batch_.SetAddedBaseMass(i, v[1]);
      sim::RobotData& d = batch_.mutable_data(i);
      d.friction = v[0];
      d.time_s = v[2];
      d.num_steps = static_cast<long>(v[3]);
      d.num_cached_points = static_cast<int>(v[4]);
      d.delassus_age = static_cast<int>(v[5]);
      d.num_touching_points = static_cast<int>(v[6]);
    });
  }
  GetRows(r, g + "/sim/q", n, nq,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).q); });
  GetRows(r, g + "/sim/u", n, nu,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).u); });
  GetRows(r, g + "/sim/q_initial", n, nq,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).q_initial); });
  GetRows(r, g + "/sim/u_initial", n, nu,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).u_initial); });
  GetRows(r, g + "/sim/joint_target_rad", n, nj,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).joint_target_rad); });
  if (model_->actuator_network) {
    GetRows(r, g + "/sim/actuator_state", n, nj * sim::ActuatorNetwork::kStateSize,
            [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).actuator_state); });
    GetRows(r, g + "/sim/joint_torque_Nm", n, nj,
            [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).joint_torque_Nm); });
  }
  GetRows(r, g + "/sim/cached_points", n, sim::kMaxContactPoints, [&](int i, const double* v) {
    for (int k = 0; k < sim::kMaxContactPoints; ++k)
      batch_.mutable_data(i).cached_points[k] = static_cast<int>(v[k]);
  });
  GetMatrices(
      r, g + "/sim/delassus", n, [&](int i) -> auto& { return batch_.mutable_data(i).delassus; });
  GetMatrices(
      r, g + "/sim/minv_jt", n, [&](int i) -> auto& { return batch_.mutable_data(i).minv_jt; });
  const int np = model_->num_contact_slots();
  GetRows(r, g + "/sim/was_touching", n, np,
          [&](int i, const double* v) { Copy(v, batch_.mutable_data(i).was_touching); });
  GetRows(r, g + "/sim/body_contact_force_G", n, 3 * nb, [&](int i, const double* v) {
    for (int b = 0; b < nb; ++b)
      batch_.mutable_data(i).body_contact_force_G[b] = Eigen::Map<const Eigen::Vector3d>(v + 3 * b);
  });
  GetRows(r, g + "/sim/foot_contact_force_G", n, 3 * nf, [&](int i, const double* v) {
    for (int f = 0; f < nf; ++f)
      batch_.mutable_data(i).foot_contact_force_G[f] = Eigen::Map<const Eigen::Vector3d>(v + 3 * f);
  });
  GetRows(r, g + "/sim/p_GF_G", n, 3 * nf, [&](int i, const double* v) {
    for (int f = 0; f < nf; ++f)
      batch_.mutable_data(i).p_GF_G[f] = Eigen::Map<const Eigen::Vector3d>(v + 3 * f);
  });
  // Environment.
  global_step_ = r.ReadScalar<int64_t>(g + "/global_step");
  std::copy_n(observations.data.begin() + static_cast<ptrdiff_t>(n.first) * observation_size_,
              observations_.size(), observations_.begin());
  if (named)
    LoadNamedRobotState(r, g);
  else
    LoadPackedRobotState(r, g);
  GetRows(r, g + "/start_p_GB_G", n, 3, [&](int i, const double* v) {
    robots_[i].start_p_GB_G = Eigen::Map<const Eigen::Vector3d>(v);
  });
  if (r.Has(g + "/track_heading"))  // absent in files written before heading tracking existed
    GetRows(r, g + "/track_heading", n, 1,
            [&](int i, const double* v) { robots_[i].track_heading = v[0] != 0.0; });
  GetRows(r, g + "/action", n, nd, [&](int i, const double* v) { Copy(v, robots_[i].action); });
  GetRows(r, g + "/last_action", n, nd,
          [&](int i, const double* v) { Copy(v, robots_[i].last_action); });
  GetRows(r, g + "/joint_pos_rel", n, nd,
          [&](int i, const double* v) { Copy(v, robots_[i].joint_pos_rel); });
  GetRows(r, g + "/joint_vel", n, nd,
          [&](int i, const double* v) { Copy(v, robots_[i].joint_vel); });
  GetRows(r, g + "/last_joint_vel", n, nd,
          [&](int i, const double* v) { Copy(v, robots_[i].last_joint_vel); });
  GetRows(r, g + "/torque_Nm", n, nd,
          [&](int i, const double* v) { Copy(v, robots_[i].torque_Nm); });
  GetRows(r, g + "/feet", n, 4 * nf, [&](int i, const double* v) {
    for (int f = 0; f < nf; ++f) {
      robots_[i].foot_contact[f] = v[4 * f] != 0.0;
      robots_[i].air_time.RestoreFoot(f, v[4 * f + 1] != 0.0, v[4 * f + 2], v[4 * f + 3]);
    }
  });
  GetRows(r, g + "/episode_terms", n, kNumRewardTerms, [&](int i, const double* v) {
    std::copy_n(v, kNumRewardTerms, robots_[i].episode_terms.begin());
  });
  stats_ = EnvStatistics{};
  ClearLevelStatistics();
}

void LocomotionEnv::MergeBlockStates(const std::vector<const h5::Reader*>& blocks,
                                     const std::string& group, h5::Writer& out) {
  // Every dataset is a per-robot array but global_step, the same scalar in every block.
  h5::ConcatenateDatasets(blocks, group, out);
  out.SetAttribute(group, "layout_version", static_cast<int64_t>(kEnvStateLayoutVersion));
}

void LocomotionEnv::LoadNamedRobotState(const h5::Reader& r, const std::string& g) {
  const Block n{first_robot_, num_robots_, config_.num_envs};
  std::vector<Rng> all(static_cast<size_t>(n.total));
  std::vector<Rng*> rngs;
  for (Rng& rng : all) rngs.push_back(&rng);
  ReadRngs(r, g + "/rng", rngs);
  for (int i = 0; i < n.count; ++i) robots_[i].rng = all[static_cast<size_t>(n.first + i)];
  const std::string rb = g + "/robot/";
  GetColumn<int64_t>(r, rb + "level", n,
                     [&](int i, int64_t v) { robots_[i].level = static_cast<int>(v); });
  GetColumn<int64_t>(r, rb + "column", n,
                     [&](int i, int64_t v) { robots_[i].column = static_cast<int>(v); });
  GetRows(r, rb + "origin_G_m", n, 3, [&](int i, const double* v) {
    robots_[i].origin_G = Eigen::Map<const Eigen::Vector3d>(v);
  });
  GetColumn<double>(r, rb + "command/lin_vel_x_mps", n,
                    [&](int i, double v) { robots_[i].command.lin_vel_x_mps = v; });
  GetColumn<double>(r, rb + "command/lin_vel_y_mps", n,
                    [&](int i, double v) { robots_[i].command.lin_vel_y_mps = v; });
  GetColumn<double>(r, rb + "command/ang_vel_yaw_rad_per_s", n,
                    [&](int i, double v) { robots_[i].command.ang_vel_yaw_rad_per_s = v; });
  GetColumn<double>(r, rb + "command/heading_rad", n,
                    [&](int i, double v) { robots_[i].command.heading_rad = v; });
  GetColumn<uint8_t>(r, rb + "fixed_command", n,
                     [&](int i, uint8_t v) { robots_[i].fixed_command = v != 0; });
  GetColumn<int64_t>(r, rb + "episode_step", n,
                     [&](int i, int64_t v) { robots_[i].episode_step = static_cast<long>(v); });
  GetColumn<uint8_t>(r, rb + "fixed_start", n,
                     [&](int i, uint8_t v) { robots_[i].fixed_start = v != 0; });
  GetColumn<double>(r, rb + "start_yaw_rad", n,
                    [&](int i, double v) { robots_[i].start_yaw_rad = v; });
}

void LocomotionEnv::LoadPackedRobotState(const h5::Reader& r, const std::string& g) {
  const Block n{first_robot_, num_robots_, config_.num_envs};
  const auto rng_state = r.ReadArray<uint64_t>(g + "/rng_state");
  if (rng_state.size() != static_cast<size_t>(n.total) * 4)
    throw Error(r.path().string() + ": " + g + "/rng_state: expected " + std::to_string(n.total) +
                " robots");
  for (int i = 0; i < n.count; ++i) {
    const size_t k = static_cast<size_t>(n.first + i) * 4;
    robots_[i].rng.set_state(
        {rng_state.data[k], rng_state.data[k + 1], rng_state.data[k + 2], rng_state.data[k + 3]});
  }
  GetRows(r, g + "/robot_scalars", n, 15, [&](int i, const double* v) {
    Robot& rb = robots_[i];
    rb.rng.set_cached_normal(v[0] != 0.0, v[1]);
    rb.level = static_cast<int>(v[2]);
    rb.column = static_cast<int>(v[3]);
    rb.origin_G = Eigen::Vector3d(v[4], v[5], v[6]);
    rb.command = {v[7], v[8], v[9], v[10]};
    rb.fixed_command = v[11] != 0.0;
    rb.episode_step = static_cast<long>(v[12]);
    rb.fixed_start = v[13] != 0.0;
    rb.start_yaw_rad = v[14];
  });
}

}  // namespace mtac::env
