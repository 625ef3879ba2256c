add_library(mtac_core STATIC output_lock.cc
  atomic_file.cc
  config.cc
  config_check.cc
  error.cc
  hdf5_handle.cc
  hdf5_reader.cc
  hdf5_writer.cc
  hdf5_bytes.cc
  hdf5_concatenate.cc
  provenance.cc
  config_recipe.cc
  yaml_difference.cc
  up_to_date.cc
  rng.cc
  rng_io.cc
  sha256.cc
  phase_profile.cc
  thread_pool.cc
  mpi_world.cc
  ${MTAC_GENERATED_DIR}/version_info.cc)
add_dependencies(mtac_core mtac_version_info)
set_source_files_properties(${MTAC_GENERATED_DIR}/version_info.cc PROPERTIES GENERATED TRUE)
target_include_directories(mtac_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(mtac_core PUBLIC yaml-cpp Eigen3::Eigen ${HDF5_C_LIBRARIES} Threads::Threads)
target_include_directories(mtac_core PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(mtac_core PRIVATE PkgConfig::NETTLE)
# MPI (docs/cluster.md): only mpi_world.cc calls it; the rest of mtac sees mpi_world.h.
if(MTAC_HAVE_MPI)
  target_link_libraries(mtac_core PRIVATE MPI::MPI_C)
  set_source_files_properties(mpi_world.cc PROPERTIES COMPILE_DEFINITIONS MTAC_HAVE_MPI)
endif()
mtac_warnings(mtac_core)
mtac_ndebug(mtac_core)
