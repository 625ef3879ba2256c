#include "mjsim/mjcf.h"

#include <cstdio>
#include <sstream>

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

namespace mtac::mjsim {
namespace {

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string Vec(const sim::Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

std::string Pose(const sim::Transform& X) {
  const Eigen::Quaterniond q(X.linear());
  return "pos=\"" + Vec(X.translation()) + "\" quat=\"" + Num(q.w()) + " " + Num(q.x()) + " " +
         Num(q.y()) + " " + Num(q.z()) + "\"";
}

void WriteBody(const sim::RobotModel& model, int b, const MjcfOptions& options,
               std::ostringstream& xml, int depth) {
  const sim::RobotDescription& d = model.description;
  const sim::BodyDescription& body = d.bodies[b];
  const std::string indent(2 * depth, ' ');
  if (body.parent < 0) {
    xml << indent << "<body name=\"" << body.name << "\" pos=\"0 0 0.6\">\n";
    xml << indent << "  <freejoint name=\"root\"/>\n";
  } else {
    const sim::JointDescription& joint = d.joints[body.joint];
    xml << indent << "<body name=\"" << body.name << "\" " << Pose(joint.X_PJ) << ">\n";
    xml << indent << "  <joint name=\"" << joint.name << "\" type=\"hinge\" axis=\""
        << Vec(joint.axis_J) << "\"/>\n";
  }
  const sim::MassProperties& m = body.mass;
  const sim::Mat3& I = m.I_Bcm_B;
  xml << indent << "  <inertial pos=\"" << Vec(m.p_BCm_B) << "\" mass=\"" << Num(m.mass_kg)
      << "\" fullinertia=\"" << Num(I(0, 0)) << " " << Num(I(1, 1)) << " " << Num(I(2, 2)) << " "
      << Num(I(0, 1)) << " " << Num(I(0, 2)) << " " << Num(I(1, 2)) << "\"/>\n";
  const std::string material =
      " friction=\"" + Num(options.friction) + " 0.005 0.0001\" contype=\"1\" conaffinity=\"0\" ";
  for (int index = 0; index < static_cast<int>(d.shapes.size()); ++index) {
    const sim::CollisionShape& s = d.shapes[index];
    if (s.body != b) continue;
    if (options.sampled_spheres && s.kind == sim::CollisionShape::Kind::kCapsule) {
      for (const sim::ContactPoint& p : model.contact_points)
        if (p.shape == index)
          xml << indent << "  <geom pos=\"" << Vec(p.p_BC_B) << "\"" << material
              << "type=\"sphere\" size=\"" << Num(p.radius_m) << "\"/>\n";
      continue;
    }
    xml << indent << "  <geom " << Pose(s.X_BS) << material;
    if (s.kind == sim::CollisionShape::Kind::kSphere)
      xml << "type=\"sphere\" size=\"" << Num(s.radius_m) << "\"/>\n";
    else
      xml << "type=\"capsule\" size=\"" << Num(s.radius_m) << " " << Num(0.5 * s.length_m)
          << "\"/>\n";
  }
  for (int c = 0; c < model.num_bodies(); ++c)
    if (d.bodies[c].parent == b) WriteBody(model, c, options, xml, depth + 1);
  xml << indent << "</body>\n";
}

}  // namespace

std::string MakeMjcf(const sim::RobotModel& model, const MjcfOptions& options) {
  const sim::SimConfig& cfg = model.config;
  std::ostringstream xml;
  xml << "<mujoco model=\"" << model.description.name << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "  <option timestep=\"" << Num(cfg.dt_s) << "\" gravity=\"0 0 " << Num(-cfg.gravity_mps2)
      << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"100\"/>\n"
      << "  <size nconmax=\"300\" njmax=\"900\"/>\n"
      // Contact stiffness: MuJoCo's time constant at 2 dt, the smallest its safety rule allows
      // (refsafe), nearest Simbody's contact (1 / omega = 9 ms for a quarter of the robot on
      // one foot at 1.5e5 N/m); MuJoCo's default 0.02 s is twice as soft (docs/simulation.md).
      << "  <default>\n    <geom solref=\"" << Num(2.0 * cfg.dt_s) << " 1\"/>\n  </default>\n";
  if (!options.asset_xml.empty()) xml << "  <asset>\n" << options.asset_xml << "  </asset>\n";
  xml << "  <worldbody>\n";
  if (options.ground_plane)
    xml << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" "
           "conaffinity=\"1\" friction=\""
        << Num(options.friction) << " 0.005 0.0001\"/>\n";
  xml << options.terrain_xml;
  WriteBody(model, 0, options, xml, 2);
  xml << "  </worldbody>\n  <actuator>\n";
  for (const sim::JointDescription& joint : model.description.joints)
    xml << "    <motor name=\"" << joint.name << "\" joint=\"" << joint.name
        << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" << Num(-cfg.torque_limit_Nm) << " "
        << Num(cfg.torque_limit_Nm) << "\"/>\n";
  xml << "  </actuator>\n</mujoco>\n";
  return xml.str();
}

std::string MujocoIdentity() {
  return std::string("mujoco ") + mj_versionString() + ", mtac model " +
         std::to_string(kMujocoModelVersion);
}

}  // namespace mtac::mjsim
