# Evaluation logic without simulation: statistics, result tables, the paper's reported numbers.
add_library(mtac_eval STATIC
  paper_results.cc
  results_table.cc
  sweep_config.cc
  trial_judge.cc
  sign_test.cc
  wilson.cc)
target_link_libraries(mtac_eval PUBLIC mtac_core)
mtac_warnings(mtac_eval)
mtac_ndebug(mtac_eval)
