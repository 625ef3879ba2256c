#include "bench/sim_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "bench/contact_work_summary.h"
#include "core/rng.h"
#include "mjsim/engine.h"
#include "sim/robot_batch.h"
#include "sim/robot_model.h"
#include "terrain/generators.h"
#include "terrain/tile_raster.h"

namespace mtac::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Resident memory of this process, kB (VmRSS of /proc/self/status).
long ResidentKb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    std::getline(in, key);
  }
  return 0;
}

// 24 m x 24 m at 0.1 m cells: "flat"; "bumpy" (uniform 0-5 cm per vertex); "stairs" (3 x 3 tiles
// of the previous work's stair pyramid at difficulty 0.7: 0.176 m steps, 0.30 m treads).
terrain::Heightfield MakeTerrain(const std::string& kind) {
  terrain::Heightfield f;
  f.nx = f.ny = 241;
  f.cell_size_m = 0.1;
  f.origin_x_m = f.origin_y_m = -12.0;
  f.height_m.assign(static_cast<size_t>(f.nx) * f.ny, 0.0f);
  Rng rng = MakeRng(2024, "sim_bench_terrain");
  if (kind == "bumpy")
    for (float& h : f.height_m) h = static_cast<float>(rng.Uniform(0.0, 0.05));
  if (kind == "stairs") {
    terrain::TileRaster tile(80, 80, 0.1, 0.005);
    terrain::PyramidStairs(tile, 0.31, 0.05 + 0.18 * 0.7, 1.0);
    for (int ix = 0; ix < f.nx; ++ix)
      for (int iy = 0; iy < f.ny; ++iy)
        f.at(ix, iy) = static_cast<float>(tile.at(std::min(ix, 239) % 80, std::min(iy, 239) % 80) *
                                          tile.vertical_scale_m);
  }
  return f;
}

struct TimingResult {
  std::string terrain, contact_method;  // "capsule/cholesky", ..., or "mujoco"
  int threads = 1;
  double us_per_physics_step = 0.0;  // per robot, one core
  double us_per_control_step = 0.0;
  double sim_s_per_wall_s = 0.0;  // all robots
  double speedup = 1.0;
  int num_diverged = 0;  // robots with a non-finite state or a base speed above 10 m/s at the end
  ContactWorkSummary contact;  // the timed steps' contact work
};

void PlaceRobots(sim::RobotBatch& batch, const terrain::Heightfield& field) {
  const int n = batch.num_robots();
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    sim::InitialState s;
    const double x = -10.0 + 20.0 * (i % side + 0.5) / side,
                 y = -10.0 + 20.0 * (i / side + 0.5) / side;
    s.p_GB_G = sim::Vec3(x, y, terrain::HeightAt(field, x, y) + 0.6);
    batch.SetInitialState(i, s);
  }
}

// Steps `control_steps` control steps with seeded random actions.
void Drive(sim::RobotBatch& batch, int control_steps, uint64_t seed) {
  std::vector<double> action(batch.model().num_dofs());
  for (int k = 0; k < control_steps; ++k) {
    for (int i = 0; i < batch.num_robots(); ++i) {
      Rng rng =
          MakeRng(seed, "sim_bench_actions", static_cast<uint64_t>(k) * batch.num_robots() + i);
      for (double& a : action) a = rng.Uniform(-0.5, 0.5);
      batch.SetAction(i, action.data());
    }
    batch.Step();
  }
}

TimingResult Time(const std::shared_ptr<const sim::RobotModel>& model,
                  const terrain::Heightfield& field, const std::string& kind, int threads,
                  const SimBenchOptions& options, bool mujoco = false) {
  sim::RobotBatch batch(model, &field, options.num_robots, threads);
  if (const auto make =
          mjsim::PhysicsFactory(mujoco ? mjsim::Engine::kMujoco : mjsim::Engine::kSimbody))
    batch.set_external_physics(make(model, batch.surface(), options.num_robots));
  PlaceRobots(batch, field);
  const double control_dt = model->config.dt_s * model->config.decimation;
  Drive(batch, static_cast<int>(0.2 / control_dt), 1);  // settle (not timed)
  const int steps = static_cast<int>(options.sim_seconds / control_dt);
  batch.ResetContactWork();
  const auto start = Clock::now();
  Drive(batch, steps, 2);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  TimingResult r;
  r.terrain = kind;
  const sim::ContactMethodConfig& method = model->config.contact.method;
  r.contact_method = mujoco ? "mujoco"
                            : (method.capsules == "segment" ? "capsule/" : "spheres/") +
                                  method.implicit_solve + (model->actuator_network ? "+net" : "");
  r.threads = batch.num_threads();
  const double robot_control_steps = static_cast<double>(steps) * options.num_robots;
  r.us_per_control_step = wall * r.threads / robot_control_steps * 1e6;
  r.us_per_physics_step = r.us_per_control_step / model->config.decimation;
  r.sim_s_per_wall_s = robot_control_steps * control_dt / wall;
  r.contact = Summarize(batch.contact_work());
  for (int i = 0; i < batch.num_robots(); ++i) {
    const sim::RobotData& d = batch.data(i);
    bool finite = true;
    for (double v : d.q) finite &= std::isfinite(v);
    if (!finite || !(sim::v_GB_G(d).norm() < 10.0)) ++r.num_diverged;
  }
  return r;
}

struct AccuracyResult {
  std::string law;  // which contact law and reference
  double dt_s = 0.0;
  double rms_base_z_mm = 0.0;
  double rms_foot_fz_percent = 0.0;  // of the mean foot load m g / 4
  double max_penetration_mm = 0.0;
};

// 2 s drop from 0.6 m onto flat ground and standing at the default pose; samples every 10 ms.
std::vector<double> Trace(const sim::SimConfig& config, double* max_pen_mm) {
  auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config));
  const terrain::Heightfield field = MakeTerrain("flat");
  sim::RobotBatch batch(model, &field, 1, 1);
  const int per_sample = static_cast<int>(std::lround(0.01 / config.dt_s));
  std::vector<double> trace, action(model->num_dofs());
  for (int k = 0; k < 200; ++k) {
    batch.SetAction(0, action.data());
    batch.StepPhysics(per_sample);
    const sim::RobotData& d = batch.data(0);
    trace.push_back(sim::p_GB_G(d).z());
    for (const auto& f : d.foot_contact_force_G) trace.push_back(f.z());
    for (const auto& p : d.p_GF_G) *max_pen_mm = std::max(*max_pen_mm, 1e3 * (0.03 - p.z()));
  }
  return trace;
}

AccuracyResult Compare(const std::string& law, const sim::SimConfig& config,
                       const std::vector<double>& reference) {
  AccuracyResult r;
  r.law = law;
  r.dt_s = config.dt_s;
  const std::vector<double> trace = Trace(config, &r.max_penetration_mm);
  const double foot_load = 52.135 * config.gravity_mps2 / 4;
  double sz = 0, sf = 0;
  int nz = 0, nf = 0;
  for (size_t k = 0; k < trace.size(); ++k) {
    const double e = trace[k] - reference[k];
    if (k % 5 == 0)
      sz += e * e, ++nz;
    else
      sf += e * e, ++nf;
  }
  r.rms_base_z_mm = 1e3 * std::sqrt(sz / nz);
  r.rms_foot_fz_percent = 100 * std::sqrt(sf / nf) / foot_load;
  return r;
}

// (1) The smooth friction law (v_eps 0.05 m/s, which the explicit law needs to be stable at
// 0.1 ms): implicit at 2 and 5 ms against explicit at 0.1 ms. (2) The standard configuration
// (v_eps 1e-3): implicit at 2 and 5 ms against implicit at 0.1 ms with A refreshed every step.
std::vector<AccuracyResult> MeasureAccuracy(const SimBenchOptions& options) {
  std::vector<AccuracyResult> results;
  double pen = 0.0;
  sim::SimConfig smooth;
  smooth.urdf = options.urdf;
  smooth.contact.friction_smoothing_mps = 0.05;
  smooth.contact.solver = "explicit";
  smooth.dt_s = 1e-4;
  const std::vector<double> explicit_ref = Trace(smooth, &pen);
  smooth.contact.solver = "implicit";
  for (double dt : {0.002, 0.005}) {
    smooth.dt_s = dt;
    results.push_back(Compare("v_eps 0.05 vs explicit 0.1 ms", smooth, explicit_ref));
  }
  sim::SimConfig standard;
  standard.urdf = options.urdf;
  standard.dt_s = 1e-4;
  standard.contact.delassus_refresh_steps = 1;
  const std::vector<double> implicit_ref = Trace(standard, &pen);
  standard.contact.delassus_refresh_steps = sim::ContactConfig{}.delassus_refresh_steps;
  for (double dt : {0.002, 0.005}) {
    standard.dt_s = dt;
    results.push_back(Compare("standard vs implicit 0.1 ms", standard, implicit_ref));
  }
  return results;
}

}  // namespace

int RunSimBench(const SimBenchOptions& options) {
  const int all = options.threads > 0
                      ? options.threads
                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  sim::SimConfig config;
  config.urdf = options.urdf;
  // The default contact method (capsules as capsules, the Cholesky solve), the same with the
  // actuator network instead of the PD, capsules with the LU solve, and the legacy method
  // (sampled spheres, LU), one right after the other on each terrain so that they compare under
  // the same machine load; MuJoCo after them.
  std::vector<std::shared_ptr<const sim::RobotModel>> models;
  struct Variant {
    const char *capsules, *solve, *actuator;
  };
  for (const Variant& v : {Variant{"segment", "cholesky", "pd"},
                           {"segment", "cholesky", "network"},
                           {"segment", "lu", "pd"},
                           {"sampled_spheres", "lu", "pd"}}) {
    sim::SimConfig c = config;
    c.contact.method.capsules = v.capsules;
    c.contact.method.implicit_solve = v.solve;
    c.actuator.model = v.actuator;
    models.push_back(std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(c)));
  }
  const auto& model = models.front();
  std::vector<TimingResult> timings;
  for (const std::string kind : {"flat", "bumpy", "stairs"}) {
    const terrain::Heightfield field = MakeTerrain(kind);
    for (const auto& m : models) {
      for (const bool mujoco : {false, true}) {
        if (mujoco && (!options.mujoco || m != models.back())) continue;
        const TimingResult one = Time(m, field, kind, 1, options, mujoco);
        timings.push_back(one);
        if (all > 1) {
          TimingResult many = Time(m, field, kind, all, options, mujoco);
          many.speedup = many.sim_s_per_wall_s / one.sim_s_per_wall_s;
          timings.push_back(many);
        }
      }
    }
  }
  // Peak memory per robot: resident growth over creating and stepping 1024 robots.
  double kb_per_robot = 0.0;
  {
    const terrain::Heightfield field = MakeTerrain("bumpy");
    const long before = ResidentKb();
    sim::RobotBatch batch(model, &field, 1024, all);
    PlaceRobots(batch, field);
    Drive(batch, 1, 3);
    kb_per_robot = static_cast<double>(ResidentKb() - before) / 1024;
  }
  const std::vector<AccuracyResult> accuracy = MeasureAccuracy(options);
  if (options.json) {
    std::printf(
        "{\"benchmark\": \"sim\", \"robots\": %d, \"dt_s\": %g, \"decimation\": %d, \"timings\": [",
        options.num_robots, config.dt_s, config.decimation);
    for (size_t k = 0; k < timings.size(); ++k) {
      const auto& t = timings[k];
      std::printf(
          "%s{\"terrain\": \"%s\", \"contact\": \"%s\", \"threads\": %d, "
          "\"us_per_physics_step\": %.2f, "
          "\"us_per_control_step\": %.1f, \"sim_s_per_wall_s\": %.1f, \"speedup\": %.2f, "
          "\"diverged\": %d, \"contact_work\": %s}",
          k ? ", " : "", t.terrain.c_str(), t.contact_method.c_str(), t.threads,
          t.us_per_physics_step, t.us_per_control_step, t.sim_s_per_wall_s, t.speedup,
          t.num_diverged, ToJson(t.contact).c_str());
    }
    std::printf("], \"kb_per_robot\": %.1f, \"accuracy\": [", kb_per_robot);
    for (size_t k = 0; k < accuracy.size(); ++k)
      std::printf(
          "%s{\"law\": \"%s\", \"dt_s\": %g, \"rms_base_z_mm\": %.3f, \"rms_foot_fz_percent\": "
          "%.2f, "
          "\"max_penetration_mm\": %.2f}",
          k ? ", " : "", accuracy[k].law.c_str(), accuracy[k].dt_s, accuracy[k].rms_base_z_mm,
          accuracy[k].rms_foot_fz_percent, accuracy[k].max_penetration_mm);
    std::printf("]}\n");
    return 0;
  }
  std::printf(
      "sim bench: ANYmal C, %d robots, dt %.1f ms, decimation %d, %.1f s simulated per run\n",
      options.num_robots, 1e3 * config.dt_s, config.decimation, options.sim_seconds);
  std::printf("%-7s %-16s %7s %16s %19s %14s %8s %9s\n", "terrain", "contact", "threads",
              "us/physics step", "us/20 ms ctrl step", "sim s/wall s", "speedup", "diverged");
  for (const auto& t : timings)
    std::printf("%-7s %-16s %7d %16.2f %19.1f %14.1f %8.2f %9d\n", t.terrain.c_str(),
                t.contact_method.c_str(), t.threads, t.us_per_physics_step, t.us_per_control_step,
                t.sim_s_per_wall_s, t.speedup, t.num_diverged);
  std::printf("(us per step: per robot on one core = wall time x threads / robot steps)\n");
  std::printf("contact work per physics step (single-thread runs):\n");
  for (const auto& t : timings)
    if (t.threads == 1 && t.contact_method != "mujoco")
      std::printf("  %-7s %-16s %s\n", t.terrain.c_str(), t.contact_method.c_str(),
                  ToText(t.contact).c_str());
  std::printf("peak resident memory per robot (1024 robots): %.1f kB\n", kb_per_robot);
  std::printf(
      "accuracy (2 s drop from 0.6 m and stand at the default pose, RMS over 10 ms samples):\n");
  for (const auto& a : accuracy)
    std::printf(
        "  %-30s implicit dt %.0f ms: RMS base z %.2f mm, RMS foot F_z %.1f %% of m g / 4, max "
        "foot penetration %.1f mm\n",
        a.law.c_str(), 1e3 * a.dt_s, a.rms_base_z_mm, a.rms_foot_fz_percent, a.max_penetration_mm);
  return 0;
}

}  // namespace mtac::bench
