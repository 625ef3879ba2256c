# mtac::stages: the pipeline's stage entry points (config in, artifact out) and play.
add_library(mtac_stages STATIC
  evaluate_stage.cc
  merge_eval_stage.cc
  play_stage.cc
  report_replays.cc
  report_stage.cc
  terrain_stage.cc
  train_expert_stage.cc
  train_high_stage.cc)
target_link_libraries(mtac_stages PUBLIC mtac_core mtac_terrain mtac_sim mtac_mjsim mtac_env mtac_rl
                      mtac_policy mtac_eval mtac_hrl mtac_view mtac_report)
mtac_warnings(mtac_stages)
