add_library(mtac_cli STATIC config_options.cc evaluate_command.cc export_command.cc terrain_command.cc play_command.cc report_command.cc tool_commands.cc training_command.cc training_freshness.cc validators.cc train_expert_command.cc train_high_command.cc view_command.cc)
target_link_libraries(mtac_cli PUBLIC mtac_core mtac_sim mtac_policy mtac_eval mtac_hrl mtac_deploy mtac_view mtac_report
                      mtac_stages mtac_bench CLI11::CLI11)
mtac_warnings(mtac_cli)

add_executable(mtac main.cc)
target_link_libraries(mtac PRIVATE mtac_cli)
set_target_properties(mtac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
mtac_warnings(mtac)
