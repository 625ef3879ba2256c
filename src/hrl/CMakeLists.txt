add_library(mtac_hrl STATIC
  categorical_policy.cc
  categorical_ppo_update.cc
  decision_clock.cc
  expert_set.cc
  high_policy_file.cc
  high_level_observation.cc
  high_level_reward.cc
  high_level_task.cc
  high_level_trainer.cc
  high_level_trainer_state.cc
  high_level_trainer_statistics.cc
  load_policy_driver.cc
  mtac_controller.cc
  mtac_policy_driver.cc
  selector.cc
  semi_mdp_gae.cc
  train_high_config.cc)
target_link_libraries(mtac_hrl PUBLIC mtac_core mtac_terrain mtac_sim mtac_env mtac_rl mtac_policy mtac_eval)
mtac_warnings(mtac_hrl)
