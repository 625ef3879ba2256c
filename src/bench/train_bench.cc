#include "bench/train_bench.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/contact_work_summary.h"
#include "core/mpi_world.h"
#include "core/phase_profile.h"
#include "env/locomotion_env.h"
#include "rl/on_policy_runner.h"
#include "sim/robot_model.h"
#include "terrain/terrain_file.h"

namespace mtac::bench {
namespace {

struct Row {
  std::string name;
  double ms = 0.0;     // per iteration (wall, or a share of its section's wall time)
  double share = 0.0;  // of the iteration's wall time
  int depth = 0;       // 0: total, 1: top-level phase, 2: inside a parallel section
};

// Wall-time rows of the top-level phases, and the phases inside a parallel section apportioned
// by their share of the section's thread time.
std::vector<Row> Rows(const PhaseProfile& p, double iteration_s) {
  const double n = p.iterations;
  const auto wall = [&](Phase phase) { return 1e3 * p.wall(phase) / n; };
  const auto inside = [&](Phase parent, Phase threads, Phase phase) {
    const double t = p.thread(threads);
    return t > 0.0 ? wall(parent) * p.thread(phase) / t : 0.0;
  };
  std::vector<Row> rows;
  const auto add = [&](const std::string& name, double ms, int depth) {
    rows.push_back({name, ms, ms / (1e3 * iteration_s), depth});
  };
  const Phase collection[] = {Phase::kPolicyInference, Phase::kPhysics,
                              Phase::kRewards,         Phase::kResets,
                              Phase::kObservations,    Phase::kCollectionOther};
  const Phase learning[] = {Phase::kReturns, Phase::kGradient, Phase::kOptimizer};
  double collection_ms = 0.0, learning_ms = 0.0;
  for (Phase phase : collection) collection_ms += wall(phase);
  for (Phase phase : learning) learning_ms += wall(phase);
  add("iteration", 1e3 * iteration_s, 0);
  add("collection", collection_ms, 0);
  for (Phase phase : collection) {
    add(std::string(PhaseName(phase)), wall(phase), 1);
    if (phase == Phase::kPhysics)
      add(std::string(PhaseName(Phase::kContactGeometry)),
          inside(Phase::kPhysics, Phase::kPhysicsThreads, Phase::kContactGeometry), 2);
  }
  add("learning", learning_ms, 0);
  for (Phase phase : learning) {
    add(std::string(PhaseName(phase)), wall(phase), 1);
    if (phase == Phase::kGradient)
      for (Phase part : {Phase::kForward, Phase::kLoss, Phase::kBackward})
        add(std::string(PhaseName(part)), inside(Phase::kGradient, Phase::kGradientThreads, part),
            2);
  }
  return rows;
}

}  // namespace

int RunTrainBench(const policy::TrainExpertConfig& config, const TrainBenchOptions& options) {
  const rl::DataParallel parallel{mpi::Rank(), mpi::Size()};
  std::unique_ptr<env::LocomotionEnv> environment_owner;
  std::unique_ptr<rl::OnPolicyRunner> runner_owner;
  mpi::RunAgreed([&] {
    auto model = std::make_shared<const sim::RobotModel>(sim::LoadRobotModel(config.sim));
    std::shared_ptr<const terrain::TerrainMap> terrain;
    if (config.env.terrain.file != "plane")
      terrain = std::make_shared<const terrain::TerrainMap>(
          terrain::ReadTerrainFile(config.env.terrain.file));
    env::RobotBlock block;
    rl::Ppo::LocalEnvs(config.ppo.num_work_shards, config.env.num_envs, parallel, block.first,
                       block.count);
    environment_owner = std::make_unique<env::LocomotionEnv>(config.env, model, terrain,
                                                             config.seed, options.threads, block);
    runner_owner = std::make_unique<rl::OnPolicyRunner>(config.ppo, *environment_owner, config.seed,
                                                        options.threads, parallel);
  });
  env::LocomotionEnv& environment = *environment_owner;
  rl::OnPolicyRunner& runner = *runner_owner;
  for (int i = 0; i < options.warmup_iterations; ++i) {
    environment.SetRewards(config.RewardsAt(runner.iteration() + 1));
    runner.RunIteration();
  }
  PhaseProfile profile;
  environment.set_phase_profile(&profile);
  runner.set_phase_profile(&profile);
  double iteration_s = 0.0;
  environment.ResetContactWork();
  const double communication_s0 = mpi::CommunicationSeconds();
  const double communication_bytes0 = mpi::CommunicationBytes();
  for (int i = 0; i < options.iterations; ++i) {
    environment.SetRewards(config.RewardsAt(runner.iteration() + 1));
    const rl::IterationStats stats = runner.RunIteration();
    iteration_s += stats.collection_time_s + stats.learning_time_s;
  }
  environment.set_phase_profile(nullptr);
  runner.set_phase_profile(nullptr);
  iteration_s /= options.iterations;
  // Rank 0's share of communication per iteration (data-parallel training, docs/cluster.md).
  const double communication_ms =
      1e3 * (mpi::CommunicationSeconds() - communication_s0) / options.iterations;
  const double received_mb =
      1e-6 * (mpi::CommunicationBytes() - communication_bytes0) / options.iterations;
  if (parallel.rank != 0) return 0;
  const double transitions = static_cast<double>(runner.ppo().storage().num_transitions());
  const std::vector<Row> rows = Rows(profile, iteration_s);
  const ContactWorkSummary contact = Summarize(environment.batch().contact_work());
  // Thread time over wall time x threads: below 1 where a thread waits for the other's robots.
  const auto efficiency = [&](Phase section, Phase threads) {
    const double wall = profile.wall(section);
    return wall > 0.0 ? profile.thread(threads) / (wall * options.threads) : 0.0;
  };
  const double physics_efficiency = efficiency(Phase::kPhysics, Phase::kPhysicsThreads);
  // Mean over slowest worker thread time: the load balance of the robots' chunks, whatever the
  // machine's load (thread time does not count waiting for a core).
  const double slowest = profile.thread(Phase::kPhysicsSlowestWorker);
  const double physics_balance =
      slowest > 0.0 ? profile.thread(Phase::kPhysicsThreads) / (options.threads * slowest) : 0.0;
  const double gradient_efficiency = efficiency(Phase::kGradient, Phase::kGradientThreads);
  if (options.json) {
    std::printf(
        "{\"name\": \"%s\", \"num_envs\": %d, \"ranks\": %d, \"threads\": %d, "
        "\"iterations\": %d, \"communication_ms\": %.3f, \"received_mb_per_iteration\": %.3f, ",
        config.name.c_str(), config.env.num_envs, parallel.size, options.threads,
        options.iterations, communication_ms, received_mb);
    std::printf("\"steps_per_s\": %.1f, \"phases_ms\": {", transitions / iteration_s);
    for (size_t i = 0; i < rows.size(); ++i)
      std::printf("%s\"%s\": %.3f", i ? ", " : "", rows[i].name.c_str(), rows[i].ms);
    std::printf(
        "}, \"physics_parallel_efficiency\": %.4f, \"physics_load_balance\": %.4f, "
        "\"gradient_parallel_efficiency\": %.4f, ",
        physics_efficiency, physics_balance, gradient_efficiency);
    std::printf("\"contact_work\": %s}\n", ToJson(contact).c_str());
    return 0;
  }
  std::printf(
      "%s: %d robots x %d steps, %d rank(s) x %d threads, %d timed iterations after %d warm-up\n",
      config.name.c_str(), config.env.num_envs, config.ppo.num_steps_per_env, parallel.size,
      options.threads, options.iterations, options.warmup_iterations);
  std::printf("%.0f policy steps/s\n\n| phase | ms / iteration | share |\n|---|---|---|\n",
              transitions / iteration_s);
  for (const Row& r : rows) {
    const char* indent = r.depth == 2   ? "&nbsp;&nbsp;&nbsp;&nbsp;"
                         : r.depth == 1 ? "&nbsp;&nbsp;"
                                        : "";
    const char* bold = r.depth == 0 ? "**" : "";
    std::printf("| %s%s%s%s | %.1f | %.1f %% |\n", indent, bold, r.name.c_str(), bold, r.ms,
                100.0 * r.share);
  }
  std::printf(
      "\nPhases inside parallel sections (indented twice) are apportioned by their share of the "
      "section's thread time.\n");
  std::printf(
      "Parallel efficiency (thread time / (wall time x threads)): physics %.2f, minibatch "
      "gradients %.2f. Physics load balance (mean / slowest worker thread time): %.2f.\n",
      physics_efficiency, gradient_efficiency, physics_balance);
  std::printf("Contact work per physics step: %s.\n", ToText(contact).c_str());
  if (parallel.size > 1)
    std::printf(
        "Rank 0 of %d (its phases; the physics of its %d robots): communication %.1f ms per "
        "iteration (%.1f %%, inside the phases above), %.2f MB received per iteration.\n",
        parallel.size, environment.num_envs(), communication_ms,
        100.0 * communication_ms / (1e3 * iteration_s), received_mb);
  return 0;
}

}  // namespace mtac::bench
