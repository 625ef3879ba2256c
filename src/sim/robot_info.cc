#include "sim/robot_info.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "sim/urdf_loader.h"

namespace mtac::sim {
namespace {

std::string Format(const char* fmt, double a, double b, double c) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

void PrintTree(const RobotModel& model, int body, int depth, std::ostream& out) {
  const auto& d = model.description;
  const auto& b = d.bodies[body];
  out << std::string(2 * depth + 2, ' ') << b.name;
  if (b.joint >= 0) {
    const auto& j = d.joints[b.joint];
    out << "  <- " << j.name << " (revolute, axis"
        << Format(" %.3f %.3f %.3f", j.axis_J.x(), j.axis_J.y(), j.axis_J.z()) << ")";
  } else {
    out << "  <- free-floating base";
  }
  out << Format("  mass %.5f kg, COM %.5f", b.mass.mass_kg, b.mass.p_BCm_B.x(), 0)
      << Format(" %.5f %.5f", b.mass.p_BCm_B.y(), b.mass.p_BCm_B.z(), 0);
  if (b.merged_links.size() > 1) out << ", merged " << b.merged_links.size() << " links";
  out << "\n";
  for (size_t c = 1; c < d.bodies.size(); ++c)
    if (d.bodies[c].parent == body) PrintTree(model, static_cast<int>(c), depth + 1, out);
}

// Every collision shape as the simulator collides it (contact.method.capsules).
void PrintCollisionShapes(const RobotModel& model, std::ostream& out) {
  const auto& d = model.description;
  out << "collision shapes as simulated (contact.method.capsules: "
      << model.config.contact.method.capsules << "; " << model.contact_points.size()
      << " contact points, " << kMaxContactsPerSphere << " touches each):\n";
  for (size_t index = 0; index < d.shapes.size(); ++index) {
    const CollisionShape& shape = d.shapes[index];
    int samples = 0;
    bool segment = false;
    for (const ContactPoint& cp : model.contact_points) {
      if (cp.shape != static_cast<int>(index)) continue;
      samples += cp.kind == ContactPoint::Kind::kSphere ? 1 : 0;
      segment |= cp.kind == ContactPoint::Kind::kCapsuleSegment;
    }
    out << "  " << shape.link_name << " (body " << d.bodies[shape.body].name << "): ";
    if (shape.kind == CollisionShape::Kind::kSphere) {
      out << Format("sphere, radius %.4f m", shape.radius_m, 0, 0);
    } else if (segment) {
      out << Format(
          "capsule, radius %.4f m, length %.4f m between cap centres, collided as a "
          "capsule",
          shape.radius_m, shape.length_m, 0);
    } else {
      out << Format("capsule, radius %.4f m, length %.4f m, sampled as %.0f spheres",
                    shape.radius_m, shape.length_m, samples);
    }
    out << (samples == 0 && !segment ? " (no contact)" : "") << "\n";
  }
}

}  // namespace

double CalcSoleDepth(const RobotModel& model, const std::vector<double>& joint_pos_rad) {
  const auto X_GB = CalcBodyPoses(model, Transform::Identity(), joint_pos_rad);
  double depth = 0.0;
  for (int point : model.feet_point) {
    const ContactPoint& cp = model.contact_points[point];
    depth = std::max(depth, -(X_GB[cp.body] * cp.p_BC_B).z() + cp.radius_m);
  }
  return depth;
}

void PrintRobotInfo(const RobotModel& model, std::ostream& out) {
  const auto& d = model.description;
  out << "robot " << d.name << " (" << d.source << ")\n";
  out << "bodies (" << d.bodies.size() << ", fixed-joint chains merged):\n";
  PrintTree(model, 0, 0, out);
  out << "DOF order (" << model.num_dofs() << "):";
  for (int dof = 0; dof < model.num_dofs(); ++dof)
    out << " " << d.joints[model.dof_joint[dof]].name;
  out << "\n";
  out << Format("total mass %.3f kg\n", d.TotalMass(), 0, 0);
  const std::vector<double> zero(model.num_joints, 0.0);
  const auto X_GB = CalcBodyPoses(model, Transform::Identity(), zero);
  out << "zero-pose feet (link frame and sphere centre, base frame, m):\n";
  for (int f = 0; f < model.num_feet(); ++f) {
    const ContactPoint& cp = model.contact_points[model.feet_point[f]];
    const std::string& link = model.config.foot_links[f];
    const auto& body = d.bodies[cp.body];
    const auto it = std::find(body.merged_links.begin(), body.merged_links.end(), link);
    const Vec3 p_link = X_GB[cp.body] * body.X_BL[it - body.merged_links.begin()].translation();
    const Vec3 p_centre = X_GB[cp.body] * cp.p_BC_B;
    out << "  " << link << Format("  frame (%.5f, %.5f, %.5f)", p_link.x(), p_link.y(), p_link.z())
        << Format("  sphere centre (%.5f, %.5f, %.5f)", p_centre.x(), p_centre.y(), p_centre.z())
        << Format("  radius %.3f\n", cp.radius_m, 0, 0);
  }
  out << Format("standing height at the default pose: sole %.4f m below the base origin\n",
                CalcSoleDepth(model, model.default_joint_pos_rad), 0, 0);
  PrintCollisionShapes(model, out);
}

int RunRobotInfo(const std::filesystem::path& urdf, std::ostream& out) {
  const RobotDescription description = LoadUrdf(urdf);
  SimConfig config;
  config.urdf = urdf.string();
  try {
    PrintRobotInfo(BuildRobotModel(description, config), out);
    return 0;
  } catch (const Error& e) {
    // Not ANYmal's names: URDF joint order, feet = sphere links whose name contains "FOOT".
    out << "note: the default DOF order and feet do not fit (" << e.what()
        << "); using the URDF's joint order\n";
  }
  config.joint_names.clear();
  for (const auto& joint : description.joints) config.joint_names.push_back(joint.name);
  config.default_joint_pos_rad.assign(config.joint_names.size(), 0.0);
  config.foot_links.clear();
  for (const auto& shape : description.shapes) {
    std::string upper = shape.link_name;
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (shape.kind == CollisionShape::Kind::kSphere && upper.find("FOOT") != std::string::npos)
      config.foot_links.push_back(shape.link_name);
  }
  PrintRobotInfo(BuildRobotModel(description, config), out);
  return 0;
}

}  // namespace mtac::sim
