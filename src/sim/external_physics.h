#pragma once
// A physics engine other than mtac's Simbody step behind a RobotBatch: the batch keeps its robots'
// RobotData (q, u, PD targets, contact outputs) and hands each active robot to the engine instead
// of StepRobot. The engine reads q, u and joint_target_rad, advances the robot and writes q, u,
// time_s, num_steps and the contact outputs back in mtac's layout (robot_model.h), so everything
// above the batch (observations, rewards, terminations, evaluation) is unchanged. Used for the
// sim-to-sim check (mjsim::MujocoPhysics, docs/simulation.md, "MuJoCo"); never for training.

#include <functional>
#include <memory>

#include "sim/robot_data.h"

namespace mtac::sim {

class TerrainSurface;

class ExternalPhysics {
 public:
  virtual ~ExternalPhysics() = default;
  // Advances robot `robot` (an index of the batch) by `num_steps` physics steps. Called from the
  // batch's worker threads, concurrently for different robots, never twice at once for one.
  // A robot whose data has num_steps == 0 was just reset (its state may differ arbitrarily from
  // the engine's last one). A failed step leaves non-finite values in q.
  virtual void Step(int robot, RobotData& data, int num_steps) = 0;
};

// Makes the engine for a batch of `num_robots` robots of `model` on `surface` (the batch's,
// RobotBatch::surface()). An empty factory means the batch's own Simbody step. The engines by
// name: mjsim/engine.h.
using ExternalPhysicsFactory = std::function<std::unique_ptr<ExternalPhysics>(
    std::shared_ptr<const RobotModel> model, const TerrainSurface& surface, int num_robots)>;

}  // namespace mtac::sim
