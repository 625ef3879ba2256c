#include "sim/simbody_instance.h"

#include <stdexcept>
#include <string>

namespace mtac::sim {

SimTK::Vec3 ToSimTK(const Vec3& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Vec3 FromSimTK(const SimTK::Vec3& v) { return Vec3(v[0], v[1], v[2]); }

namespace {

SimTK::Transform ToSimTKTransform(const Transform& X) {
  const Mat3 R = X.linear();
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return SimTK::Transform(SimTK::Rotation(m, true), ToSimTK(Vec3(X.translation())));
}

SimTK::MassProperties ToSimTKMass(const MassProperties& m) {
  const Mat3& I = m.I_Bcm_B;
  const SimTK::Inertia I_cm(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  return SimTK::MassProperties(m.mass_kg, ToSimTK(m.p_BCm_B),
                               I_cm.shiftFromMassCenter(-ToSimTK(m.p_BCm_B), m.mass_kg));
}

}  // namespace

std::unique_ptr<SimbodyInstance> BuildSimbodyInstance(const RobotModel& model,
                                                      double added_base_mass_kg) {
  auto inst = std::make_unique<SimbodyInstance>();
  inst->added_base_mass_kg = added_base_mass_kg;
  const auto& d = model.description;
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    MassProperties mass = d.bodies[b].mass;
    if (b == 0 && added_base_mass_kg != 0.0) {
      mass.mass_kg += added_base_mass_kg;  // a point mass at the base COM; may be negative
      if (!(mass.mass_kg > 0.0)) throw std::invalid_argument("added base mass leaves no base mass");
    }
    const SimTK::Body::Rigid body(ToSimTKMass(mass));
    if (b == 0) {
      inst->mobod.push_back(SimTK::MobilizedBody::Free(inst->matter.Ground(), SimTK::Transform(),
                                                       body, SimTK::Transform()));
    } else {
      const JointDescription& joint = d.joints[d.bodies[b].joint];
      // Pin rotates about z of F and M: align z with the joint axis.
      const SimTK::Rotation R_JF(SimTK::UnitVec3(ToSimTK(joint.axis_J)), SimTK::ZAxis);
      const SimTK::Transform X_PF = ToSimTKTransform(joint.X_PJ) * SimTK::Transform(R_JF);
      inst->mobod.push_back(SimTK::MobilizedBody::Pin(inst->mobod[joint.parent_body], X_PF, body,
                                                      SimTK::Transform(R_JF)));
    }
  }
  inst->system.setUseUniformBackground(true);
  inst->state = inst->system.realizeTopology();
  inst->system.realizeModel(inst->state);
  const SimTK::State& s = inst->state;
  if (s.getNQ() != model.nq || s.getNU() != model.nu)
    throw std::logic_error("Simbody coordinate count differs from the robot model");
  for (size_t b = 1; b < d.bodies.size(); ++b) {
    const int j = d.bodies[b].joint;
    if (inst->mobod[b].getFirstQIndex(s) != RobotModel::kQBase + j ||
        inst->mobod[b].getFirstUIndex(s) != RobotModel::kUBase + j)
      throw std::logic_error("Simbody coordinate layout differs from the robot model at body " +
                             d.bodies[b].name);
  }
  return inst;
}

}  // namespace mtac::sim
