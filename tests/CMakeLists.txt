include(Catch)
add_library(mtac_test_main STATIC catch_main.cc)
target_link_libraries(mtac_test_main PUBLIC Catch2::Catch2)

# One test binary per module, tests/<module>/*_test.cc, registered with CTest test by test.
# MTAC_TEST_DATA_DIR points at tests/data; MTAC_SOURCE_DIR at the repository root.
function(mtac_add_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE mtac_test_main ${ARGN})
  target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${module}_tests PRIVATE
    MTAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MTAC_BINARY="$<TARGET_FILE_DIR:mtac>/mtac")
  mtac_warnings(${module}_tests)
  catch_discover_tests(${module}_tests TEST_PREFIX "${module}/" WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                       PROPERTIES TIMEOUT 300)
endfunction()

foreach(module core terrain sim mjsim env rl policy eval hrl deploy view report stages cli)
  if(TARGET mtac_${module})
    mtac_add_module_tests(${module} mtac_${module})
  endif()
endforeach()

# It includes Simbody's headers, which are not C++20 (src/sim/CMakeLists.txt).
set_source_files_properties(sim/recorded_contact_test.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
# GCC 12's false -Wmaybe-uninitialized inside the AVX-512 intrinsics of Eigen's dense products,
# as for mtac_sim (src/sim/CMakeLists.txt).
if(TARGET sim_tests)
  target_compile_options(sim_tests PRIVATE -Wno-maybe-uninitialized)
endif()

if(TARGET cli_tests)
  add_dependencies(cli_tests mtac)
  # mpirun for tests/cli/mpi_evaluate_test.cc and mpi_train_test.cc (skipped without MPI).
  if(MTAC_HAVE_MPI)
    target_compile_definitions(cli_tests PRIVATE MTAC_HAVE_MPI=1 MTAC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  else()
    target_compile_definitions(cli_tests PRIVATE MTAC_HAVE_MPI=0 MTAC_MPIEXEC="mpirun")
  endif()
  target_link_libraries(cli_tests PRIVATE PNG::PNG)  # view_command_test reads screenshots
endif()

# The numbers do not depend on the machine's BLAS / LAPACK (docs/building.md, "Math libraries").
if(TARGET sim_tests)
  add_test(NAME math/libraries_pinned_against_openblas
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/math_libraries_test.sh
                   $<TARGET_FILE:mtac> $<TARGET_FILE:sim_tests> ${CMAKE_SOURCE_DIR})
  set_tests_properties(math/libraries_pinned_against_openblas PROPERTIES SKIP_RETURN_CODE 77
                       TIMEOUT 300)
endif()

# A full disk fails every writing stage cleanly (tests/scripts/full_disk_test.sh).
if(TARGET mtac)
  add_test(NAME cli/full_disk_fails_cleanly
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/full_disk_test.sh $<TARGET_FILE:mtac>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli/full_disk_fails_cleanly PROPERTIES TIMEOUT 300)
endif()
