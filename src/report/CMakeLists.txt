# mtac::report: what the report stage assembles: evaluation data read back, result tables per
# terrain type, paired comparisons, curriculum tables, the inputs' provenance, training and
# evaluation plots (gnuplot) and the README.
add_library(mtac_report STATIC
  curriculum_table.cc
  gait_diagram.cc
  gnuplot.cc
  high_level_training_plots.cc
  paired_comparison.cc
  report_data.cc
  report_inputs.cc
  report_plots.cc
  report_readme.cc
  replay_plan.cc
  report_text.cc
  results_table.cc
  sim_to_sim.cc
  terrain_tables.cc
  tracking_figures.cc
  training_plots.cc)
target_link_libraries(mtac_report PUBLIC mtac_core mtac_policy mtac_eval mtac_hrl)
mtac_warnings(mtac_report)
