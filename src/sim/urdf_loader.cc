#include "sim/urdf_loader.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "core/error.h"

namespace mtac::sim {
namespace {

Transform ToTransform(const urdf::Pose& pose) {
  const auto& r = pose.rotation;
  Transform X = Transform::Identity();
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

MassProperties LinkMass(const urdf::Link& link) {
  MassProperties m;
  if (!link.inertial) return m;
  const auto& in = *link.inertial;
  m.mass_kg = in.mass;
  Mat3 I_C;  // inertia about the COM in the inertial frame C
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  m.I_Bcm_B = I_C;
  return TransformMass(m, ToTransform(in.origin));  // COM at C's origin, re-expressed in link
}

class Builder {
 public:
  Builder(RobotDescription& robot, const std::string& source) : robot_(robot), source_(source) {}

  // Adds `link` to `body` at X_BL, then recurses into its children.
  void AddLink(const urdf::Link& link, int body, const Transform& X_BL) {
    BodyDescription& b = robot_.bodies[body];
    b.merged_links.push_back(link.name);
    b.X_BL.push_back(X_BL);
    b.mass = CombineMass(b.mass, TransformMass(LinkMass(link), X_BL));
    for (const auto& collision : link.collision_array)
      AddCollision(*collision, link.name, body, X_BL);
    for (const auto& joint : link.child_joints) {
      const auto child =
          std::find_if(link.child_links.begin(), link.child_links.end(),
                       [&](const auto& l) { return l->name == joint->child_link_name; });
      if (child == link.child_links.end())
        throw Error(source_ + ": joint '" + joint->name + "': child link '" +
                    joint->child_link_name + "' not found");
      const Transform X_BJ = X_BL * ToTransform(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        AddLink(**child, body, X_BJ);
      } else if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
        AddJoint(*joint, **child, body, X_BJ);
      } else {
        throw Error(source_ + ": joint '" + joint->name +
                    "': expected a revolute, continuous or fixed joint (prismatic, planar and "
                    "floating joints are not supported)");
      }
    }
  }

 private:
  void AddJoint(const urdf::Joint& joint, const urdf::Link& child, int parent,
                const Transform& X_PJ) {
    JointDescription j;
    j.name = joint.name;
    j.parent_body = parent;
    j.child_body = static_cast<int>(robot_.bodies.size());
    j.X_PJ = X_PJ;
    const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-9))
      throw Error(source_ + ": joint '" + joint.name +
                  "': expected a non-zero <axis xyz>, got 0 0 0");
    j.axis_J = axis.normalized();
    if (joint.limits) {
      j.effort_limit_Nm = joint.limits->effort;
      j.velocity_limit_rad_per_s = joint.limits->velocity;
    }
    BodyDescription b;
    b.name = child.name;
    b.parent = parent;
    b.joint = static_cast<int>(robot_.joints.size());
    robot_.joints.push_back(j);
    robot_.bodies.push_back(b);
    AddLink(child, j.child_body, Transform::Identity());
  }

  void AddCollision(const urdf::Collision& c, const std::string& link_name, int body,
                    const Transform& X_BL) {
    if (!c.geometry) return;
    CollisionShape shape;
    shape.link_name = link_name;
    shape.body = body;
    shape.X_BS = X_BL * ToTransform(c.origin);
    if (c.geometry->type == urdf::Geometry::SPHERE) {
      shape.kind = CollisionShape::Kind::kSphere;
      shape.radius_m = static_cast<const urdf::Sphere&>(*c.geometry).radius;
    } else if (c.geometry->type == urdf::Geometry::CYLINDER) {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
      shape.kind = CollisionShape::Kind::kCapsule;
      shape.radius_m = cyl.radius;
      shape.length_m = cyl.length;
    } else {
      return;  // boxes and meshes carry no contact in mtac
    }
    if (!(shape.radius_m > 0.0))
      throw Error(source_ + ": link '" + link_name + "': collision radius must be positive");
    robot_.shapes.push_back(shape);
  }

  RobotDescription& robot_;
  const std::string& source_;
};

}  // namespace

RobotDescription ParseUrdf(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw Error(source + ": not a valid URDF (urdfdom could not parse it)");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw Error(source + ": URDF has no root link");
  RobotDescription robot;
  robot.name = model->getName();
  robot.source = source;
  BodyDescription base;
  base.name = root->name;
  robot.bodies.push_back(base);
  Builder(robot, source).AddLink(*root, 0, Transform::Identity());
  for (const auto& body : robot.bodies)
    if (!(body.mass.mass_kg > 0.0))
      throw Error(source + ": body '" + body.name + "': expected a positive total mass, got " +
                  std::to_string(body.mass.mass_kg));
  return robot;
}

RobotDescription LoadUrdf(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseUrdf(text.str(), path.string());
}

}  // namespace mtac::sim
