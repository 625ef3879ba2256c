add_library(mtac_hrl STATIC
  categorical_policy.cc
  categorical_ppo_update.cc
  decision_clock.cc
  high_level_observation.cc
  high_level_reward.cc
  selector.cc
  semi_mdp_gae.cc)
target_link_libraries(mtac_hrl PUBLIC mtac_env mtac_rl)
mtac_warnings(mtac_hrl)
