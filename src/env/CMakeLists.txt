# mtac::env. mtac_env_api: the header-only vectorised-environment interface that rl trains against
# (no Simbody). The Simbody locomotion environment library is added to this file separately.
add_library(mtac_env_api INTERFACE)
target_include_directories(mtac_env_api INTERFACE ${CMAKE_SOURCE_DIR}/src)

# mtac_env: the locomotion environment (commands, observations, rewards, curriculum, and the
# vectorised environment over the simulator).
add_library(mtac_env STATIC
  commands.cc
  env_state_io.cc
  env_statistics.cc
  feet_air_time.cc
  locomotion_env.cc
  locomotion_env_observation.cc
  observations.cc
  reward_schedule.cc
  rewards.cc
  terrain_curriculum.cc)
target_link_libraries(mtac_env PUBLIC mtac_env_api mtac_core mtac_sim mtac_terrain)
mtac_warnings(mtac_env)
