#include "sim/robot_model.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "sim/urdf_loader.h"

namespace mtac::sim {
namespace {

// Capsule of length L sampled as ceil(L / spacing) + 1 spheres from one cap centre to the other.
void AddCapsuleSamples(const CollisionShape& shape, int index, double spacing_m,
                       std::vector<ContactPoint>& out) {
  const int n = std::max(2, static_cast<int>(std::ceil(shape.length_m / spacing_m - 1e-9)) + 1);
  for (int i = 0; i < n; ++i) {
    const double s = -0.5 * shape.length_m + shape.length_m * i / (n - 1);
    ContactPoint p;
    p.body = shape.body;
    p.p_BC_B = shape.X_BS * Vec3(0, 0, s);
    p.radius_m = shape.radius_m;
    p.shape = index;
    out.push_back(p);
  }
}

// A capsule collided whole: its two end spheres, then its segment (robot_model.h).
void AddCapsuleSegment(const CollisionShape& shape, int index, std::vector<ContactPoint>& out) {
  ContactPoint p;
  p.body = shape.body;
  p.radius_m = shape.radius_m;
  p.shape = index;
  const Vec3 a = shape.X_BS * Vec3(0, 0, -0.5 * shape.length_m);
  const Vec3 b = shape.X_BS * Vec3(0, 0, 0.5 * shape.length_m);
  p.kind = ContactPoint::Kind::kCapsuleEnd;
  p.p_BC_B = a;
  out.push_back(p);
  p.p_BC_B = b;
  out.push_back(p);
  p.kind = ContactPoint::Kind::kCapsuleSegment;
  p.p_BC_B = a;
  p.p_BD_B = b;
  out.push_back(p);
}

}  // namespace

RobotModel BuildRobotModel(RobotDescription description, const SimConfig& config,
                           const std::string& base_dir) {
  RobotModel model;
  model.description = std::move(description);
  model.config = config;
  const RobotDescription& d = model.description;
  const std::string& src = d.source;
  if (const std::string problem = config.Validate(); !problem.empty())
    throw Error("sim: " + problem);
  model.num_joints = static_cast<int>(d.joints.size());
  model.implicit_contact = config.contact.solver == "implicit";
  model.cholesky_solve = config.contact.method.implicit_solve == "cholesky";
  if (config.actuator.model == "network") {
    if (static_cast<int>(d.joints.size()) > ActuatorNetwork::kMaxJoints)
      throw Error(src + ": sim.actuator.model network drives at most " +
                  std::to_string(ActuatorNetwork::kMaxJoints) + " joints, the robot has " +
                  std::to_string(d.joints.size()));
    std::filesystem::path net(config.actuator.network_file);
    if (net.is_relative()) net = std::filesystem::path(base_dir) / net;
    model.actuator_network = std::make_shared<const ActuatorNetwork>(ActuatorNetwork::Load(net));
  }
  model.nq = RobotModel::kQBase + model.num_joints;
  model.nu = RobotModel::kUBase + model.num_joints;
  if (model.nu > 48) throw Error(src + ": at most 42 revolute joints are supported");
  if (static_cast<int>(config.joint_names.size()) != model.num_joints)
    throw Error(src + ": has " + std::to_string(model.num_joints) +
                " revolute joints but sim.joint_names lists " +
                std::to_string(config.joint_names.size()));
  model.default_joint_pos_rad.assign(model.num_joints, 0.0);
  for (size_t dof = 0; dof < config.joint_names.size(); ++dof) {
    const int j = d.FindJoint(config.joint_names[dof]);
    if (j < 0)
      throw Error(src + ": sim.joint_names[" + std::to_string(dof) +
                  "]: no revolute joint named '" + config.joint_names[dof] + "'");
    for (int other : model.dof_joint)
      if (other == j)
        throw Error("sim.joint_names: joint '" + config.joint_names[dof] + "' listed twice");
    model.dof_joint.push_back(j);
    model.default_joint_pos_rad[j] = config.default_joint_pos_rad[dof];
  }
  for (size_t f = 0; f < config.foot_links.size(); ++f) {
    const std::string& link = config.foot_links[f];
    int found = -1;
    for (size_t s = 0; s < d.shapes.size(); ++s)
      if (d.shapes[s].link_name == link && d.shapes[s].kind == CollisionShape::Kind::kSphere)
        found = static_cast<int>(s);
    if (found < 0)
      throw Error(src + ": sim.foot_links[" + std::to_string(f) + "]: no link '" + link +
                  "' with a collision sphere");
    ContactPoint p;
    p.body = d.shapes[found].body;
    p.p_BC_B = d.shapes[found].X_BS.translation();
    p.radius_m = d.shapes[found].radius_m;
    p.foot = static_cast<int>(f);
    p.shape = found;
    model.feet_point.push_back(static_cast<int>(model.contact_points.size()));
    model.contact_points.push_back(p);
  }
  const bool segments = config.contact.method.capsules == "segment";
  for (size_t index = 0; index < d.shapes.size(); ++index) {
    const CollisionShape& shape = d.shapes[index];
    const int s = static_cast<int>(index);
    if (shape.kind == CollisionShape::Kind::kCapsule && segments) {
      AddCapsuleSegment(shape, s, model.contact_points);
    } else if (shape.kind == CollisionShape::Kind::kCapsule) {
      AddCapsuleSamples(shape, s, config.contact.capsule_sample_spacing_m, model.contact_points);
    } else {
      bool is_foot = false;
      for (const auto& link : config.foot_links) is_foot |= shape.link_name == link;
      if (is_foot) continue;
      ContactPoint p;
      p.body = shape.body;
      p.p_BC_B = shape.X_BS.translation();
      p.radius_m = shape.radius_m;
      p.shape = s;
      model.contact_points.push_back(p);
    }
  }
  model.body_joint_chain.resize(d.bodies.size());
  for (size_t b = 1; b < d.bodies.size(); ++b) {
    const auto& body = d.bodies[b];
    model.body_joint_chain[b] = model.body_joint_chain[body.parent];
    model.body_joint_chain[b].push_back(body.joint);
  }
  return model;
}

RobotModel LoadRobotModel(const SimConfig& config, const std::string& base_dir) {
  std::filesystem::path path(config.urdf);
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  return BuildRobotModel(LoadUrdf(path), config, base_dir);
}

std::vector<Transform> CalcBodyPoses(const RobotModel& model, const Transform& X_GB0,
                                     const std::vector<double>& joint_pos_rad) {
  const auto& d = model.description;
  std::vector<Transform> X_GB(d.bodies.size(), X_GB0);
  for (size_t b = 1; b < d.bodies.size(); ++b) {
    const int j = d.bodies[b].joint;
    const auto& joint = d.joints[j];
    const Transform rotation(Eigen::AngleAxisd(joint_pos_rad[j], joint.axis_J));
    X_GB[b] = X_GB[d.bodies[b].parent] * joint.X_PJ * rotation;
  }
  return X_GB;
}

}  // namespace mtac::sim
