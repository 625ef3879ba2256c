#pragma once
// A batch of N robots of one model on one terrain, stepped in parallel. Robots are
// split into contiguous chunks, one per thread; each thread owns its own Simbody Systems (one per
// added-base-mass value in use) and scratch, so a robot's trajectory is bit-identical for any
// thread count. Step() allocates nothing.
//
//   auto model = std::make_shared<const RobotModel>(LoadRobotModel(config));
//   RobotBatch batch(model, &heightfield, 1024, 2);  // builds the contact surface once
//   batch.SetInitialState(i, state);        // or leave the default standing drop from 0.6 m
//   batch.SetAction(i, action);            // num_dofs values in DOF order
//   batch.Step();                          // one control step = decimation physics steps
//   const RobotData& d = batch.data(i);    // q, u, contact forces (robot_data.h accessors)

#include <memory>
#include <vector>

#include "core/thread_pool.h"
#include "sim/contact_work.h"
#include "sim/robot_data.h"
#include "sim/robot_model.h"
#include "terrain/heightfield.h"

namespace mtac {
struct PhaseProfile;
}

namespace mtac::sim {

struct SimbodyInstance;
class TerrainSurface;
class ExternalPhysics;

class RobotBatch {
 public:
  // `field` must outlive the batch. Its contact surface (model config contact.terrain_surface,
  // terrain_surface.h) is built here once and shared by all threads.
  RobotBatch(std::shared_ptr<const RobotModel> model, const terrain::Heightfield* field,
             int num_robots, int num_threads);
  ~RobotBatch();

  int num_robots() const { return static_cast<int>(data_.size()); }
  int num_threads() const { return pool_.num_threads(); }
  const RobotModel& model() const { return *model_; }
  const RobotData& data(int robot) const { return data_[robot]; }
  // Writable data, for restoring a saved state exactly (env checkpoints); set the added base mass
  // with SetAddedBaseMass first, since it selects the Simbody instance.
  RobotData& mutable_data(int robot) { return data_[robot]; }
  const TerrainSurface& surface() const { return *surface_; }

  // PD targets from an action (num_dofs values, DOF order), held until the next call.
  void SetAction(int robot, const double* action);
  // One control step (config.decimation physics steps) for every active robot.
  void Step();
  // `num_steps` physics steps for every active robot.
  void StepPhysics(int num_steps);
  // An inactive robot is not stepped: its data stays as it is until it is made active again
  // (evaluation stops simulating robots whose trial is decided). All robots start active. While
  // some are inactive, the active ones are shared evenly among the threads; a robot's trajectory
  // does not depend on which thread steps it.
  void SetActive(int robot, bool active);
  bool active(int robot) const { return active_[robot] != 0; }
  int num_active() const { return num_active_; }

  // Initial state, restored exactly by Reset(robot).
  void SetInitialState(int robot, const InitialState& state);
  void Reset(int robot);

  // Domain randomisation hooks (docs/previous_work.md, section 4).
  void SetFriction(int robot, double friction);
  // Added base mass (kg), rounded to config.added_mass_step_kg; takes effect immediately.
  void SetAddedBaseMass(int robot, double added_mass_kg);
  // Sets (not adds) the base's horizontal world velocity, as legged_gym's pushes do.
  void SetBaseHorizontalVelocity(int robot, double vx_mps, double vy_mps);

  // Steps every robot with `physics` instead of mtac's Simbody step from now on
  // (external_physics.h; the sim-to-sim check); null returns to Simbody. The contact-work counters
  // then stay at zero.
  void set_external_physics(std::unique_ptr<ExternalPhysics> physics);

  // Adds the physics section's thread time and its contact geometry to `profile` (thread_s,
  // core/phase_profile.h) from now on; null stops timing.
  void set_phase_profile(PhaseProfile* profile);
  // The batch's threads, for per-robot work of the environment around the physics.
  ThreadPool& pool() { return pool_; }

  // The contact work of all physics steps since construction or the last ResetContactWork
  // (contact_work.h): counted always, for the benchmarks.
  ContactWork contact_work() const;
  void ResetContactWork();

 private:
  struct Worker;
  SimbodyInstance& InstanceFor(Worker& worker, double added_mass_kg);
  void RunPhysics(int num_steps);  // StepPhysics without the profile's bookkeeping

  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<const TerrainSurface> surface_;
  std::vector<RobotData> data_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<uint8_t> active_;  // per robot
  int num_active_ = 0;
  std::vector<int> active_list_;  // scratch: the active robots, rebuilt by StepPhysics
  bool instances_ready_ = false;  // every worker has an instance for every added mass in use
  PhaseProfile* profile_ = nullptr;
  std::unique_ptr<ExternalPhysics> external_;
  ThreadPool pool_;
};

}  // namespace mtac::sim
