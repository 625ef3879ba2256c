#include "sim/robot_batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/phase_profile.h"
#include "sim/external_physics.h"
#include "sim/physics_step.h"

namespace mtac::sim {

struct RobotBatch::Worker {
  std::vector<std::unique_ptr<SimbodyInstance>> instances;  // one per added mass in use
  StepScratch scratch;
  double physics_s = 0.0;  // thread time, while a profile is attached
  double contact_geometry_s = 0.0;
};

RobotBatch::RobotBatch(std::shared_ptr<const RobotModel> model, const terrain::Heightfield* field,
                       int num_robots, int num_threads)
    : model_(std::move(model)), pool_(std::max(1, std::min(num_threads, std::max(1, num_robots)))) {
  ThrowUnless(num_robots > 0,
              "sim batch: expected a positive number of robots, got " + std::to_string(num_robots));
  ThrowUnless(field != nullptr && field->nx > 1 && field->ny > 1,
              "sim batch: expected a terrain heightfield of at least 2 x 2 vertices");
  surface_ = std::make_unique<const TerrainSurface>(*field, model_->config.contact,
                                                    MaxContactRadius(*model_));
  data_.reserve(num_robots);
  for (int i = 0; i < num_robots; ++i) data_.push_back(MakeRobotData(*model_));
  active_.assign(num_robots, 1);
  num_active_ = num_robots;
  active_list_.reserve(num_robots);
  for (int w = 0; w < pool_.num_threads(); ++w) {
    auto worker = std::make_unique<Worker>();
    worker->scratch = MakeStepScratch(*model_);
    workers_.push_back(std::move(worker));
    InstanceFor(*workers_.back(), 0.0);
  }
}

RobotBatch::~RobotBatch() = default;

void RobotBatch::set_external_physics(std::unique_ptr<ExternalPhysics> physics) {
  external_ = std::move(physics);
}

SimbodyInstance& RobotBatch::InstanceFor(Worker& worker, double added_mass_kg) {
  for (auto& inst : worker.instances)
    if (inst->added_base_mass_kg == added_mass_kg) return *inst;
  worker.instances.push_back(BuildSimbodyInstance(*model_, added_mass_kg));
  return *worker.instances.back();
}

void RobotBatch::SetAction(int robot, const double* action) {
  sim::SetAction(*model_, action, data_[robot]);
}

void RobotBatch::Step() { StepPhysics(model_->config.decimation); }

void RobotBatch::set_phase_profile(PhaseProfile* profile) {
  profile_ = profile;
  for (auto& worker : workers_)
    worker->scratch.contact_geometry_s = profile ? &worker->contact_geometry_s : nullptr;
}

void RobotBatch::StepPhysics(int num_steps) {
  RunPhysics(num_steps);
  if (!profile_) return;
  double slowest = 0.0;
  for (auto& worker : workers_) {
    slowest = std::max(slowest, worker->physics_s);
    profile_->thread(Phase::kPhysicsThreads) += worker->physics_s;
    profile_->thread(Phase::kContactGeometry) += worker->contact_geometry_s;
    worker->physics_s = worker->contact_geometry_s = 0.0;
  }
  profile_->thread(Phase::kPhysicsSlowestWorker) += slowest;
}

void RobotBatch::RunPhysics(int num_steps) {
  // Robots are dealt to the workers in small blocks as they free up (a robot's cost varies with
  // its contacts: static halves left one worker waiting 6-8 % of the time). A robot's result does
  // not depend on which worker steps it: every worker holds an instance for every added mass in
  // use (built here, before the threads run), and a step reads nothing else of the instance.
  const bool all = num_active_ == num_robots();
  if (!all) {
    active_list_.clear();
    for (int i = 0; i < num_robots(); ++i)
      if (active_[i]) active_list_.push_back(i);
  }
  if (!instances_ready_) {
    for (auto& worker : workers_)
      for (const RobotData& d : data_) InstanceFor(*worker, d.added_base_mass_kg);
    instances_ready_ = true;
  }
  const int n = all ? num_robots() : static_cast<int>(active_list_.size());
  constexpr int kBlock = 4;
  std::atomic<int> next{0};
  auto job = [&](int w) {
    Worker& worker = *workers_[w];
    const ScopedThreadTime timer(profile_ ? &worker.physics_s : nullptr);
    for (int b = next.fetch_add(kBlock, std::memory_order_relaxed); b < n;
         b = next.fetch_add(kBlock, std::memory_order_relaxed))
      for (int a = b; a < std::min(n, b + kBlock); ++a) {
        const int robot = all ? a : active_list_[a];
        RobotData& d = data_[robot];
        if (external_) {
          external_->Step(robot, d, num_steps);
          continue;
        }
        SimbodyInstance& inst = InstanceFor(worker, d.added_base_mass_kg);  // exists: found only
        for (int k = 0; k < num_steps; ++k) StepRobot(*model_, *surface_, inst, worker.scratch, d);
      }
  };
  pool_.ParallelFor(pool_.num_threads(), job);
}

void RobotBatch::SetActive(int robot, bool active) {
  ThrowUnless(robot >= 0 && robot < num_robots(),
              "sim batch: robot " + std::to_string(robot) + " out of range");
  if ((active_[robot] != 0) == active) return;
  active_[robot] = active ? 1 : 0;
  num_active_ += active ? 1 : -1;
}

void RobotBatch::SetInitialState(int robot, const InitialState& state) {
  sim::SetInitialState(*model_, state, data_[robot]);
}

void RobotBatch::Reset(int robot) { ResetRobot(*model_, data_[robot]); }

void RobotBatch::SetFriction(int robot, double friction) {
  ThrowUnless(friction >= 0.0,
              "sim batch: friction must be non-negative, got " + std::to_string(friction));
  data_[robot].friction = friction;
}

void RobotBatch::SetAddedBaseMass(int robot, double added_mass_kg) {
  const double step = model_->config.added_mass_step_kg;
  const double quantised = step * std::round(added_mass_kg / step);
  ThrowUnless(quantised > -model_->description.bodies[0].mass.mass_kg,
              "sim batch: added base mass " + std::to_string(added_mass_kg) +
                  " kg leaves the base without mass");
  data_[robot].added_base_mass_kg = quantised;
  data_[robot].delassus_age = 1 << 30;
  instances_ready_ = false;
}

void RobotBatch::SetBaseHorizontalVelocity(int robot, double vx_mps, double vy_mps) {
  data_[robot].u[3] = vx_mps;
  data_[robot].u[4] = vy_mps;
}

ContactWork RobotBatch::contact_work() const {
  ContactWork total;
  for (const auto& worker : workers_) total += worker->scratch.work;
  return total;
}

void RobotBatch::ResetContactWork() {
  for (auto& worker : workers_) worker->scratch.work = ContactWork{};
}

}  // namespace mtac::sim
