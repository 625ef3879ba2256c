# mtac::rl: networks, Gaussian policy, Adam, rollout storage, GAE, PPO, checkpoints and the
# built-in point-mass task. Depends on mtac_core, Eigen and the header-only env interface.
add_library(mtac_rl STATIC
  activation.cc
  actor_critic.cc
  adam.cc
  checkpoint.cc
  episode_stats.cc
  gae.cc
  gaussian.cc
  gemm_rate.cc
  bf16_gemm.cc
  mlp.cc
  mlp_bf16.cc
  on_policy_runner.cc
  ppo.cc
  ppo_loss.cc
  ppo_shard.cc
  rollout_storage.cc
  training_log.cc
  training_session.cc
  tasks/point_mass_env.cc)
find_package(Threads REQUIRED)
target_link_libraries(mtac_rl PUBLIC mtac_core mtac_env_api Eigen3::Eigen Threads::Threads)
# Eigen's matrix products get their packing buffers from the stack (alloca) up to this many bytes
# instead of from malloc: glibc serves such large blocks with mmap/munmap, and the page faults of
# a fresh mapping on every product made the PPO update several times slower. Two blocks of at
# most 2 MiB each fit the default 8 MiB thread stacks. PUBLIC, so that every translation unit
# linking mtac_rl instantiates Eigen's products the same way.
target_compile_definitions(mtac_rl PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=2097152)
mtac_warnings(mtac_rl)
mtac_ndebug(mtac_rl)
