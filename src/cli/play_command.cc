#include "cli/play_command.h"

#include <cstdio>
#include <memory>

#include "cli/validators.h"
#include "core/output_lock.h"
#include "core/up_to_date.h"
#include "report/training_plots.h"
#include "stages/play_stage.h"

namespace mtac::cli {

void AddPlayCommand(CLI::App& app) {
  auto o = std::make_shared<stages::PlayOptions>();
  auto gait = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "play",
      "Run a trained policy with a fixed command; write rollouts (HDF5) and a gait diagram (PNG)");
  command->add_option("--policy", o->policy, "Policy file: an expert or a high-level (MTAC) policy")
      ->required();
  command->add_option("--terrain", o->terrain, "Terrain file, or 'plane'");
  command->add_option("--command", o->command, "v_x v_y yaw_rate (m/s, m/s, rad/s)")
      ->check(FiniteNumber());
  auto heading = std::make_shared<double>(0.0);
  CLI::Option* heading_option =
      command
          ->add_option("--heading", *heading,
                       "Hold this heading (rad) with the heading controller; the yaw rate of "
                       "--command is then ignored")
          ->check(FiniteNumber());
  command->add_option("--duration", o->duration_s, "Seconds per episode (at most one hour)")
      ->check(FiniteNumber())
      ->check(CLI::Range(1e-3, 3600.0));
  command->add_option("--episodes", o->num_episodes, "Episodes, run in parallel")
      ->check(CLI::Range(1, 4096));
  command->add_option("--seed", o->seed, "Seed of the episodes");
  command->add_option("--course", o->course, "Start at this course of the terrain file");
  command->add_option("--out", o->out, "Rollout file (.h5)")->required();
  command->add_option("--gait-plot", *gait, "Gait diagram PNG of episode 0");
  command->add_option("--threads", o->num_threads, "Worker threads")->check(CLI::Range(1, 256));
  command
      ->add_option("--engine", o->engine,
                   "Physics engine: simbody (the training engine) or mujoco (the sim-to-sim check)")
      ->check(CLI::IsMember({"simbody", "mujoco"}));
  auto force = std::make_shared<bool>(false);
  command->add_flag("--force", *force, "Run even when --out is up to date");
  command->callback([o, gait, heading, heading_option, force] {
    if (!gait->empty()) o->gait_plot = *gait;
    if (heading_option->count() > 0) o->heading_rad = *heading;
    const OutputLock lock(o->out);
    if (!*force && (gait->empty() || std::filesystem::exists(*gait)) &&
        CheckFreshness(o->out, stages::PlayHeader(*o)).freshness == Freshness::kUpToDate) {
      std::printf("play: %s is up to date\n", o->out.c_str());
      return;
    }
    const auto s = stages::RunPlay(*o);
    std::printf(
        "play: %d episodes of %.1f s at command (%.2f, %.2f, %.2f): %d falls; mean |v_x error| "
        "%.3f m/s, "
        "mean |v_xy error| %.3f m/s, mean |yaw rate error| %.3f rad/s; mean swing %.3f s, %.2f "
        "touch-downs "
        "per foot per s; feet-air-time term %+.3f per s (t_air %.3f s at touch-down); mean "
        "distance %.2f m; wrote %s\n",
        s.num_episodes, o->duration_s, o->command[0], o->command[1], o->command[2], s.num_falls,
        s.mean_abs_vx_error_mps, s.mean_lin_vel_error_mps, s.mean_abs_yaw_rate_error_rad_per_s,
        s.mean_swing_time_s, s.touchdowns_per_foot_per_s, s.feet_air_time_term_per_s,
        s.mean_touchdown_air_time_s, s.mean_distance_m, o->out.c_str());
  });
}

void AddPlotTrainingCommand(CLI::App& app) {
  auto policies = std::make_shared<std::vector<std::filesystem::path>>();
  auto out = std::make_shared<std::filesystem::path>();
  CLI::App* command =
      app.add_subcommand("plot-training", "Plot the training curves of policy files (PNG)");
  command->add_option("--policy", *policies, "Policy files (repeatable)")->required();
  command->add_option("--out", *out, "PNG to write")->required();
  command->callback([policies, out] {
    report::WriteTrainingCurves(*policies, *out);
    std::printf("plot-training: wrote %s\n", out->c_str());
  });
}

}  // namespace mtac::cli
