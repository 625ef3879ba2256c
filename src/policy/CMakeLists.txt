# mtac::policy: trained low-level policy files (experts, the generalist), their training config,
# batched inference and the PolicyDriver interface that evaluate and play drive robots with.
add_library(mtac_policy STATIC
  expert_training_log.cc
  policy_file.cc
  policy_inference.cc
  single_policy_driver.cc
  train_expert_config.cc
  train_expert_continuation.cc)
target_link_libraries(mtac_policy PUBLIC mtac_core mtac_sim mtac_env mtac_rl)
mtac_warnings(mtac_policy)
