# Benchmarks behind `mtac bench ...`: one file per benchmark (nn_bench.cc, sim_bench.cc, ...),
# each linking the module it measures.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(bench_sources)
  add_library(mtac_bench STATIC ${bench_sources})
  target_link_libraries(mtac_bench PUBLIC mtac_core mtac_terrain mtac_sim mtac_mjsim mtac_env mtac_rl mtac_policy
                        mtac_hrl)
  mtac_warnings(mtac_bench)
endif()
