#pragma once
// MuJoCo 2.2.2 behind a sim::RobotBatch (sim/external_physics.h): the sim-to-sim check runs the
// evaluation protocol unchanged with MuJoCo stepping the robots (docs/simulation.md, "MuJoCo").
//
// Each robot has its own copy of the compiled model (the robot of mjcf.h and a terrain height
// field) and its own mjData. The height field is a window of window_m x window_m around the robot,
// sampled from the previous work's collision mesh at spacing_m (terrain/mesh_raster.h: a riser is
// a ramp one fine sample wide). When the base is more than recentre_m from the window's centre,
// the window moves: its samples lie on one lattice of the whole map, so the surface under the
// robot does not change when it moves. A whole 1 x 5 row at 1 cm would take 3.5 million samples
// per course and robot; a 4 m window takes 0.16 million. MuJoCo 2.2.2 collides a geom with every
// triangular prism of the field under it (up to 50 contacts per pair, each normal turned radial to
// the sphere or capsule): a finer field gives more contacts per foot and a slower solve, a coarser
// one a wider riser ramp. The default 1 cm is the choice of docs/simulation.md, "MuJoCo".
//
// Per call: the robot's q, u and PD targets are written into its mjData (mtac's layout mapped onto
// MuJoCo's: the free joint's qpos is p then the quaternion, its qvel v_GB_G then w_GB_B), the PD
// drive law sets the motors (drive_torque.h) before every mj_step, and q, u, time and the contact
// outputs come back: the force of every contact on a foot sphere into foot_contact_force_G, on any
// other geom into its body's body_contact_force_G (world frame, the last physics step), the foot
// sphere centres at the last step's start into p_GF_G, MuJoCo's contact count into
// num_touching_points. A step MuJoCo rejects (its bad-acceleration warning, after which it resets
// the data) leaves NaN in q, which the environment reports as a simulation failure.

#include <memory>
#include <string>
#include <vector>

#include "mjsim/mujoco_model.h"
#include "sim/external_physics.h"
#include "sim/robot_model.h"
#include "sim/terrain_surface.h"

namespace mtac::mjsim {

struct MujocoPhysicsOptions {
  double window_m = 4.0;     // side of the height field window
  double spacing_m = 0.01;   // its sample spacing (eval::TrialConfig::mujoco_hfield_spacing_m)
  double recentre_m = 0.75;  // base offset from the window centre (either axis) that moves it
  // The robot's capsules as its model's sampled spheres (MjcfOptions::sampled_spheres; the model
  // must have contact.method.capsules "sampled_spheres"), instead of MuJoCo's capsules.
  bool sampled_spheres = false;
};

class MujocoPhysics : public sim::ExternalPhysics {
 public:
  // `surface` (the batch's, RobotBatch::surface()) must outlive this; its collision mesh (or, for
  // the "bilinear" surface, its heightfield) is what the windows sample. Throws mtac::Error when
  // the map is smaller than a window or the options are out of range.
  MujocoPhysics(std::shared_ptr<const sim::RobotModel> robot, const sim::TerrainSurface& surface,
                int num_robots, const MujocoPhysicsOptions& options = {});
  ~MujocoPhysics() override;

  void Step(int robot, sim::RobotData& data, int num_steps) override;

  // How many times robot `robot`'s window has been sampled (1 after its first step; each sampling
  // allocates its raster once, about every 0.75 m of travel, never per step).
  int num_window_moves(int robot) const;

 private:
  struct Slot;
  void MoveWindow(Slot& slot, double x_m, double y_m) const;
  void WriteState(const sim::RobotData& data, Slot& slot) const;
  void ReadState(Slot& slot, sim::RobotData& data) const;

  std::shared_ptr<const sim::RobotModel> robot_;
  const sim::TerrainSurface& surface_;
  MujocoPhysicsOptions options_;
  std::shared_ptr<const MujocoModel> template_;  // compiled once; each slot copies its mjModel
  int hfield_ = -1, hfield_geom_ = -1, window_samples_ = 0;
  double z0_m_ = 0.0, range_m_ = 1.0;  // the window's elevation map: z = z0 + range * sample
  std::vector<int> geom_body_;         // MuJoCo geom -> mtac body, -1 for the terrain
  std::vector<int> geom_foot_;         // MuJoCo geom -> foot, -1 for other geoms
  std::vector<int> foot_geom_;         // foot -> MuJoCo geom
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace mtac::mjsim
