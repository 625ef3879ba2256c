#include "mjsim/mujoco_model.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "core/error.h"

namespace mtac::mjsim {
namespace {

// MuJoCo's warnings go to stderr, the first one only, instead of MUJOCO_LOG.TXT in the working
// directory: the engine reads the warning counters itself (mujoco_physics.cc).
void Warning(const char* message) {
  static std::atomic<bool> shown{false};
  if (!shown.exchange(true))
    std::fprintf(stderr, "mujoco: warning: %s (further MuJoCo warnings not shown)\n", message);
}

}  // namespace

MujocoModel::MujocoModel(const std::string& xml, const sim::RobotModel& robot,
                         const std::string& source,
                         const std::vector<HeightFieldData>& height_fields) {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = Warning; });
  // The MJCF reaches the compiler through a virtual file system: nothing is written to disk.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "mtac_robot.xml";
  ThrowUnless(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) == 0,
              source + ": MuJoCo's virtual file system is full");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  model_.reset(mj_loadXML(name, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  ThrowUnless(model_ != nullptr, source + ": MuJoCo cannot compile the model: " + error);
  for (const HeightFieldData& h : height_fields) {
    const int id = mj_name2id(model_.get(), mjOBJ_HFIELD, h.name.c_str());
    if (id < 0 || model_->hfield_nrow[id] != h.nrow || model_->hfield_ncol[id] != h.ncol)
      throw Error(source + ": no " + std::to_string(h.nrow) + " x " + std::to_string(h.ncol) +
                  " height field " + h.name);
    std::copy(h.normalized.begin(), h.normalized.end(),
              model_->hfield_data + model_->hfield_adr[id]);
  }
  const sim::RobotDescription& d = robot.description;
  base_body_ = mj_name2id(model_.get(), mjOBJ_BODY, d.bodies[0].name.c_str());
  ThrowUnless(base_body_ > 0, source + ": no base body " + d.bodies[0].name);
  for (int dof = 0; dof < robot.num_dofs(); ++dof) {
    const std::string& joint_name = d.joints[robot.dof_joint[dof]].name;
    const int j = mj_name2id(model_.get(), mjOBJ_JOINT, joint_name.c_str());
    const int a = mj_name2id(model_.get(), mjOBJ_ACTUATOR, joint_name.c_str());
    ThrowUnless(j >= 0 && model_->jnt_type[j] == mjJNT_HINGE && a >= 0,
                source + ": joint " + joint_name + " is not a hinge with a motor");
    qpos_of_dof_.push_back(model_->jnt_qposadr[j]);
    qvel_of_dof_.push_back(model_->jnt_dofadr[j]);
    actuator_of_dof_.push_back(a);
  }
}

std::shared_ptr<const MujocoModel> BuildMujocoModel(
    const sim::RobotModel& robot, const std::string& xml,
    const std::vector<HeightFieldData>& height_fields) {
  return std::make_shared<const MujocoModel>(xml, robot, robot.description.source + " (MJCF)",
                                             height_fields);
}

}  // namespace mtac::mjsim
