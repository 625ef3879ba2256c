#include "sim/robot_energy.h"

#include <vector>

namespace mtac::sim {

RobotMomentum CalcRobotMomentum(const RobotModel& model, const RobotData& data) {
  const auto& d = model.description;
  Transform X_GB0 = Transform::Identity();
  X_GB0.linear() = q_GB(data).normalized().toRotationMatrix();
  X_GB0.translation() = p_GB_G(data);
  std::vector<double> joint_pos(model.num_joints);
  for (int j = 0; j < model.num_joints; ++j) joint_pos[j] = data.q[RobotModel::kQBase + j];
  const std::vector<Transform> X_GB = CalcBodyPoses(model, X_GB0, joint_pos);
  // Body angular velocities and centre-of-mass velocities: base twist plus each joint in the chain.
  std::vector<Vec3> w(d.bodies.size()), v_cm(d.bodies.size()), p_cm(d.bodies.size());
  RobotMomentum out;
  double total_mass = 0.0;
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    p_cm[b] = X_GB[b] * d.bodies[b].mass.p_BCm_B;
    w[b] = w_GB_G(data);
    v_cm[b] = v_GB_G(data) + w_GB_G(data).cross(p_cm[b] - X_GB[0].translation());
    for (int j : model.body_joint_chain[b]) {
      const auto& joint = d.joints[j];
      const Transform X_GJ = X_GB[joint.parent_body] * joint.X_PJ;
      const Vec3 axis_G = X_GJ.linear() * joint.axis_J;
      const double qd = data.u[RobotModel::kUBase + j];
      w[b] += axis_G * qd;
      v_cm[b] += axis_G.cross(p_cm[b] - X_GJ.translation()) * qd;
    }
    const double m = d.bodies[b].mass.mass_kg;
    const Mat3 R = X_GB[b].linear();
    const Mat3 I_G = R * d.bodies[b].mass.I_Bcm_B * R.transpose();
    out.kinetic_energy_J += 0.5 * m * v_cm[b].squaredNorm() + 0.5 * w[b].dot(I_G * w[b]);
    out.potential_energy_J += m * model.config.gravity_mps2 * p_cm[b].z();
    out.linear_momentum_G += m * v_cm[b];
    out.p_GCm_G += m * p_cm[b];
    total_mass += m;
  }
  out.p_GCm_G /= total_mass;
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    const double m = d.bodies[b].mass.mass_kg;
    const Mat3 R = X_GB[b].linear();
    const Mat3 I_G = R * d.bodies[b].mass.I_Bcm_B * R.transpose();
    out.angular_momentum_Cm_G += I_G * w[b] + (p_cm[b] - out.p_GCm_G).cross(m * v_cm[b]);
  }
  return out;
}

}  // namespace mtac::sim
