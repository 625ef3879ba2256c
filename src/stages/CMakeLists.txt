add_library(mtac_stages STATIC
  gnuplot.cc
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
  train_expert_stage.cc
  training_log.cc
  training_plots.cc)
target_link_libraries(mtac_stages PUBLIC mtac_terrain mtac_env mtac_rl mtac_eval)
mtac_warnings(mtac_stages)
