#include "mjsim/mujoco_physics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

#include "core/error.h"
#include "mjsim/drive_torque.h"
#include "mjsim/mjcf.h"
#include "mjsim/mjcf_terrain.h"
#include "terrain/mesh_raster.h"

namespace mtac::mjsim {

struct MujocoPhysics::Slot {
  mjModel* model = nullptr;  // this robot's copy: its own height field window
  mjData* data = nullptr;
  double centre_x_m = 0.0, centre_y_m = 0.0;
  int num_moves = 0;
  bool fresh = true;  // reset MuJoCo's data before the next step (new slot, or after a failure)
  ~Slot() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

namespace {

std::string Meters(double v) { return std::to_string(v) + " m"; }

// The largest lattice point x0 + k * spacing not above v.
double FloorToLattice(double v, double x0, double spacing) {
  return x0 + spacing * std::floor((v - x0) / spacing + 1e-9);
}

}  // namespace

MujocoPhysics::MujocoPhysics(std::shared_ptr<const sim::RobotModel> robot,
                             const sim::TerrainSurface& surface, int num_robots,
                             const MujocoPhysicsOptions& options)
    : robot_(std::move(robot)), surface_(surface), options_(options) {
  const terrain::Heightfield& f = surface_.field();
  ThrowUnless(options_.spacing_m > 0.0 && options_.window_m > options_.spacing_m,
              "MuJoCo engine: expected 0 < spacing_m < window_m, got " +
                  Meters(options_.spacing_m) + " and " + Meters(options_.window_m));
  // A leg reaches at most 0.75 m from the base: the whole robot stays inside its window.
  ThrowUnless(options_.recentre_m > 0.0 && options_.recentre_m + 0.75 <= 0.5 * options_.window_m,
              "MuJoCo engine: recentre_m " + Meters(options_.recentre_m) +
                  " leaves the robot outside its " + Meters(options_.window_m) + " window");
  window_samples_ = static_cast<int>(std::lround(options_.window_m / options_.spacing_m)) + 1;
  const double span = (window_samples_ - 1) * options_.spacing_m;
  ThrowUnless((f.nx - 1) * f.cell_size_m >= span && (f.ny - 1) * f.cell_size_m >= span,
              "MuJoCo engine: the terrain (" + Meters((f.nx - 1) * f.cell_size_m) + " x " +
                  Meters((f.ny - 1) * f.cell_size_m) + ") is smaller than one " + Meters(span) +
                  " window");
  const auto [lo, hi] = std::minmax_element(f.height_m.begin(), f.height_m.end());
  z0_m_ = *lo;
  range_m_ = std::max(1e-3, static_cast<double>(*hi - *lo));

  terrain::Heightfield flat;
  flat.nx = flat.ny = window_samples_;
  flat.cell_size_m = options_.spacing_m;
  flat.height_m.assign(static_cast<size_t>(window_samples_) * window_samples_,
                       static_cast<float>(z0_m_));
  const double friction = robot_->config.contact.friction;
  const MujocoTerrain t = MakeHeightFieldTerrain(flat, friction, "terrain", z0_m_, range_m_);
  ThrowUnless(
      !options_.sampled_spheres || robot_->config.contact.method.capsules == "sampled_spheres",
      "MuJoCo engine: sampled spheres need a model with contact.method.capsules "
      "sampled_spheres, got " +
          robot_->config.contact.method.capsules);
  MjcfOptions mjcf;
  mjcf.friction = friction;
  mjcf.sampled_spheres = options_.sampled_spheres;
  mjcf.asset_xml = t.asset_xml;
  mjcf.terrain_xml = t.worldbody_xml;
  template_ = BuildMujocoModel(*robot_, MakeMjcf(*robot_, mjcf), {t.data});
  const mjModel* m = template_->get();
  hfield_ = mj_name2id(m, mjOBJ_HFIELD, "terrain");
  hfield_geom_ = mj_name2id(m, mjOBJ_GEOM, "terrain");
  ThrowUnless(hfield_ >= 0 && hfield_geom_ >= 0, "MuJoCo engine: no terrain height field");

  // Geoms to mtac's bodies (by name) and feet (the sphere at the foot's contact point).
  const sim::RobotDescription& d = robot_->description;
  geom_body_.assign(m->ngeom, -1);
  geom_foot_.assign(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (body == 0) continue;  // the world's terrain
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    for (int b = 0; b < robot_->num_bodies(); ++b)
      if (name && d.bodies[b].name == name) geom_body_[g] = b;
    ThrowUnless(geom_body_[g] >= 0, "MuJoCo engine: a geom on an unknown body");
  }
  for (int foot = 0; foot < robot_->num_feet(); ++foot) {
    const sim::ContactPoint& p = robot_->contact_points[robot_->feet_point[foot]];
    int found = -1;
    for (int g = 0; g < m->ngeom; ++g)
      if (geom_body_[g] == p.body && m->geom_type[g] == mjGEOM_SPHERE &&
          std::abs(m->geom_size[3 * g] - p.radius_m) < 1e-12 &&
          (Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g) - p.p_BC_B).norm() < 1e-9)
        found = g;
    ThrowUnless(found >= 0, "MuJoCo engine: no sphere geom for foot " + std::to_string(foot));
    geom_foot_[found] = foot;
    foot_geom_.push_back(found);
  }
  slots_.resize(num_robots);
  for (auto& slot : slots_) slot = std::make_unique<Slot>();
}

MujocoPhysics::~MujocoPhysics() = default;

int MujocoPhysics::num_window_moves(int robot) const { return slots_[robot]->num_moves; }

void MujocoPhysics::MoveWindow(Slot& slot, double x_m, double y_m) const {
  const terrain::Heightfield& f = surface_.field();
  const double h = options_.spacing_m, span = (window_samples_ - 1) * h;
  const double fx1 = f.origin_x_m + (f.nx - 1) * f.cell_size_m,
               fy1 = f.origin_y_m + (f.ny - 1) * f.cell_size_m;
  // The window's corner on the map's lattice of spacing h, the window inside the map.
  const double x0 =
      std::max(f.origin_x_m, std::min(FloorToLattice(x_m - 0.5 * span, f.origin_x_m, h),
                                      FloorToLattice(fx1 - span, f.origin_x_m, h)));
  const double y0 =
      std::max(f.origin_y_m, std::min(FloorToLattice(y_m - 0.5 * span, f.origin_y_m, h),
                                      FloorToLattice(fy1 - span, f.origin_y_m, h)));
  float* out = slot.model->hfield_data + slot.model->hfield_adr[hfield_];
  const int n = window_samples_;
  const auto put = [&](int ix, int iy, double z_m) {  // MuJoCo: rows along y, columns along x
    out[static_cast<size_t>(iy) * n + ix] =
        static_cast<float>(std::clamp((z_m - z0_m_) / range_m_, 0.0, 1.0));
  };
  if (surface_.is_trimesh()) {
    const terrain::Heightfield w =
        terrain::RasterizeCollisionMesh(surface_.mesh(), x0, y0, x0 + span, y0 + span, h);
    ThrowUnless(w.nx == n && w.ny == n, "MuJoCo engine: internal error: window of " +
                                            std::to_string(w.nx) + " x " + std::to_string(w.ny));
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) put(ix, iy, w.at(ix, iy));
  } else {
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) put(ix, iy, terrain::HeightAt(f, x0 + ix * h, y0 + iy * h));
  }
  slot.centre_x_m = x0 + 0.5 * span;
  slot.centre_y_m = y0 + 0.5 * span;
  double* pos = slot.model->geom_pos + 3 * hfield_geom_;
  pos[0] = slot.centre_x_m;
  pos[1] = slot.centre_y_m;
  pos[2] = z0_m_;
  ++slot.num_moves;
}

void MujocoPhysics::WriteState(const sim::RobotData& d, Slot& slot) const {
  using sim::RobotModel;
  mjData* md = slot.data;
  const int bq = template_->base_qpos(), bv = template_->base_qvel();
  for (int k = 0; k < 3; ++k) md->qpos[bq + k] = d.q[4 + k];  // p_GB_G
  for (int k = 0; k < 4; ++k) md->qpos[bq + 3 + k] = d.q[k];  // w x y z
  const Eigen::Matrix3d R_GB = sim::q_GB(d).normalized().toRotationMatrix();
  const Eigen::Vector3d w_GB_B = R_GB.transpose() * sim::w_GB_G(d);
  for (int k = 0; k < 3; ++k) {
    md->qvel[bv + k] = d.u[3 + k];  // v_GB_G
    md->qvel[bv + 3 + k] = w_GB_B[k];
  }
  for (int dof = 0; dof < robot_->num_dofs(); ++dof) {
    const int joint = robot_->dof_joint[dof];
    md->qpos[template_->qpos_of_dof(dof)] = d.q[RobotModel::kQBase + joint];
    md->qvel[template_->qvel_of_dof(dof)] = d.u[RobotModel::kUBase + joint];
  }
}

void MujocoPhysics::ReadState(Slot& slot, sim::RobotData& d) const {
  using sim::RobotModel;
  const mjData* md = slot.data;
  const int bq = template_->base_qpos(), bv = template_->base_qvel();
  for (int k = 0; k < 3; ++k) d.q[4 + k] = md->qpos[bq + k];
  for (int k = 0; k < 4; ++k) d.q[k] = md->qpos[bq + 3 + k];
  const Eigen::Matrix3d R_GB = sim::q_GB(d).normalized().toRotationMatrix();
  const Eigen::Vector3d w_GB_G = R_GB * Eigen::Map<const Eigen::Vector3d>(md->qvel + bv + 3);
  for (int k = 0; k < 3; ++k) {
    d.u[k] = w_GB_G[k];
    d.u[3 + k] = md->qvel[bv + k];
  }
  for (int dof = 0; dof < robot_->num_dofs(); ++dof) {
    const int joint = robot_->dof_joint[dof];
    d.q[RobotModel::kQBase + joint] = md->qpos[template_->qpos_of_dof(dof)];
    d.u[RobotModel::kUBase + joint] = md->qvel[template_->qvel_of_dof(dof)];
  }
  // Contact outputs of the last physics step.
  for (auto& F : d.body_contact_force_G) F.setZero();
  for (auto& F : d.foot_contact_force_G) F.setZero();
  for (int i = 0; i < md->ncon; ++i) {
    const mjContact& c = md->contact[i];
    mjtNum f[6];
    mj_contactForce(slot.model, md, i, f);
    // The force on geom2 in the contact frame (normal from geom1 to geom2, then the tangents);
    // geom1 receives its opposite.
    const Eigen::Vector3d F_G =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.frame).transpose() *
        Eigen::Vector3d(f[0], f[1], f[2]);
    for (const auto& [geom, sign] : {std::pair{c.geom2, 1.0}, std::pair{c.geom1, -1.0}}) {
      if (geom_foot_[geom] >= 0)
        d.foot_contact_force_G[geom_foot_[geom]] += sign * F_G;
      else if (geom_body_[geom] >= 0)
        d.body_contact_force_G[geom_body_[geom]] += sign * F_G;
    }
  }
  for (int foot = 0; foot < robot_->num_feet(); ++foot)
    d.p_GF_G[foot] = Eigen::Map<const Eigen::Vector3d>(md->geom_xpos + 3 * foot_geom_[foot]);
  d.num_touching_points = md->ncon;
}

void MujocoPhysics::Step(int robot, sim::RobotData& d, int num_steps) {
  Slot& slot = *slots_[robot];
  if (!slot.model) {
    slot.model = mj_copyModel(nullptr, template_->get());
    slot.data = mj_makeData(slot.model);
    ThrowUnless(slot.model && slot.data,
                "MuJoCo engine: out of memory for robot " + std::to_string(robot));
  }
  if (d.num_steps == 0 || slot.fresh) {  // a new episode
    slot.fresh = false;
    mj_resetData(slot.model, slot.data);
    for (int g = 0; g < slot.model->ngeom; ++g) slot.model->geom_friction[3 * g] = d.friction;
    MoveWindow(slot, d.q[4], d.q[5]);
  }
  WriteState(d, slot);
  int before[3];
  const int kinds[3] = {mjWARN_BADQACC, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL};
  for (int k = 0; k < 3; ++k) before[k] = slot.data->warning[kinds[k]].number;
  for (int step = 0; step < num_steps; ++step) {
    SetDriveTorques(*template_, *robot_, d.joint_target_rad.data(), d.actuator_state, slot.data);
    mj_step(slot.model, slot.data);
    for (int k = 0; k < 3; ++k)
      if (slot.data->warning[kinds[k]].number != before[k]) {
        // Rejected (MuJoCo reset its data) or contacts dropped: a simulation failure.
        std::fill(d.q.begin(), d.q.end(), std::numeric_limits<double>::quiet_NaN());
        d.time_s += (step + 1) * robot_->config.dt_s;
        d.num_steps += step + 1;
        slot.fresh = true;  // start afresh when the robot is reset
        return;
      }
  }
  ReadState(slot, d);
  d.time_s += num_steps * robot_->config.dt_s;
  d.num_steps += num_steps;
  if (std::max(std::abs(d.q[4] - slot.centre_x_m), std::abs(d.q[5] - slot.centre_y_m)) >
      options_.recentre_m)
    MoveWindow(slot, d.q[4], d.q[5]);
}

}  // namespace mtac::mjsim
