#mtac::report : what the report stage assembles : evaluation data read back, result tables,
#paired comparisons, curriculum tables, training and evaluation plots(gnuplot) and README text.
add_library(
    mtac_report STATIC curriculum_table.cc gnuplot.cc high_level_training_plots.cc paired_comparison
        .cc report_data.cc report_plots.cc report_text.cc results_table.cc training_plots.cc)
    target_link_libraries(mtac_report PUBLIC mtac_core mtac_policy mtac_eval mtac_hrl)
        mtac_warnings(mtac_report)
