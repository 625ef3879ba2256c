# mtac::eval: the evaluation protocol: sweep config, trial plans, the completion rule, trial
# batches run with a PolicyDriver, recorded rollouts, statistics and the paper's reported numbers.
add_library(mtac_eval STATIC
  evaluation_file.cc
  paper_results.cc
  rollout_recorder.cc
  sign_test.cc
  sweep_config.cc
  trial_batch.cc
  trial_judge.cc
  trial_plan.cc
  trial_rollout.cc
  wilson.cc)
target_link_libraries(mtac_eval PUBLIC mtac_core mtac_terrain mtac_sim mtac_env mtac_policy)
mtac_warnings(mtac_eval)
mtac_ndebug(mtac_eval)
