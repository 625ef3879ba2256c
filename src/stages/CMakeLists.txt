add_library(mtac_stages STATIC
  evaluate_stage.cc
  expert_set.cc
  gnuplot.cc
  high_level_training_plots.cc
  high_policy_file.cc
  mtac_controller.cc
  mtac_policy_driver.cc
  play_stage.cc
  policy_driver.cc
  policy_file.cc
  policy_inference.cc
  report_data.cc
  report_plots.cc
  report_stage.cc
  rollout_recorder.cc
  terrain_stage.cc
  train_expert_config.cc
  train_expert_continuation.cc
  train_expert_stage.cc
  train_high_config.cc
  train_high_stage.cc
  training_log.cc
  training_plots.cc
  curriculum_table.cc
  trial_rollout.cc)
target_link_libraries(mtac_stages PUBLIC mtac_terrain mtac_env mtac_rl mtac_eval mtac_hrl)
mtac_warnings(mtac_stages)
