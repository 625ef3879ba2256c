# mtac_sim: ANYmal-style quadrupeds from URDF, simulated with Simbody on terrain heightfields.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mtac_sim STATIC ${sim_sources})
target_include_directories(mtac_sim PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_include_directories(mtac_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mtac_sim PUBLIC mtac_core Eigen3::Eigen SimTKsimbody SimTKmath SimTKcommon
                      ${urdfdom_LIBRARIES})
if(TARGET mtac_terrain)
  target_link_libraries(mtac_sim PUBLIC mtac_terrain)
endif()
# Client code must define NDEBUG exactly when the Simbody library was built with it (a mismatch
# changes State's layout and crashes in realizeTopology): PUBLIC, so every includer matches.
if(MTAC_SIMBODY_NDEBUG)
  target_compile_definitions(mtac_sim PUBLIC NDEBUG)
endif()
find_package(Threads REQUIRED)
target_link_libraries(mtac_sim PUBLIC Threads::Threads)
mtac_warnings(mtac_sim)
# Simbody 3.7's headers do not compile as C++20 (ambiguous rewritten operator== of its index
# types), so the files that include them are C++17 and see only C++17 headers of mtac.
set_source_files_properties(simbody_instance.cc physics_step.cc robot_batch.cc
                            PROPERTIES COMPILE_OPTIONS "-std=c++17")
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when inlining
# Eigen's matrix-product packing (avx512fintrin.h, _mm512_extractf64x4_pd).
target_compile_options(mtac_sim PRIVATE -Wno-maybe-uninitialized)
