#include "sim/robot_description.h"

#include <algorithm>

namespace mtac::sim {
namespace {

// Inertia of a point mass at offset d about the origin: m (|d|^2 I - d d^T).
Mat3 PointInertia(double mass_kg, const Vec3& d) {
  return mass_kg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

MassProperties CombineMass(const MassProperties& a, const MassProperties& b) {
  MassProperties sum;
  sum.mass_kg = a.mass_kg + b.mass_kg;
  if (sum.mass_kg <= 0.0) return sum;
  sum.p_BCm_B = (a.mass_kg * a.p_BCm_B + b.mass_kg * b.p_BCm_B) / sum.mass_kg;
  sum.I_Bcm_B = a.I_Bcm_B + PointInertia(a.mass_kg, a.p_BCm_B - sum.p_BCm_B) + b.I_Bcm_B +
                PointInertia(b.mass_kg, b.p_BCm_B - sum.p_BCm_B);
  return sum;
}

MassProperties TransformMass(const MassProperties& m_C, const Transform& X_BC) {
  MassProperties m_B;
  m_B.mass_kg = m_C.mass_kg;
  m_B.p_BCm_B = X_BC * m_C.p_BCm_B;
  const Mat3 R_BC = X_BC.linear();
  m_B.I_Bcm_B = R_BC * m_C.I_Bcm_B * R_BC.transpose();
  return m_B;
}

double RobotDescription::TotalMass() const {
  double total = 0.0;
  for (const auto& body : bodies) total += body.mass.mass_kg;
  return total;
}

int RobotDescription::FindJoint(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

int RobotDescription::BodyOfLink(const std::string& link_name) const {
  for (size_t i = 0; i < bodies.size(); ++i) {
    const auto& links = bodies[i].merged_links;
    if (std::find(links.begin(), links.end(), link_name) != links.end()) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace mtac::sim
