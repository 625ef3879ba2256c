cmake_minimum_required(VERSION 3.22)
project(mtac VERSION 0.1.0 LANGUAGES C CXX)

# mtac: a C++ pipeline reproducing "MTAC: Hierarchical RL-based Multi-gait Terrain-adaptive
# Quadruped Controller". Modules depend one way: core <- terrain <- sim <- env <- rl <- stages <- cli.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# NDEBUG is never set globally: Debian's libsimbody is a checked build, and client code that
# includes Simbody headers must match the NDEBUG setting of the Simbody library it links
# (see docs/building.md). Modules that do not include Simbody headers add it themselves.
set(CMAKE_CXX_FLAGS_RELEASE "-O3")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")
# No implicit fused multiply-add: results then follow the written expressions (and the previous
# work's formulas) bit for bit, whatever the CPU. Explicit SIMD kernels (Eigen's GEMM) still use FMA.
add_compile_options(-ffp-contract=off)
option(MTAC_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
if(MTAC_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# ONNX 1.12 and its protobuf types (libonnx-dev, libprotobuf-dev): mtac export (src/deploy).
find_package(Protobuf REQUIRED)
find_package(ONNX REQUIRED CONFIG)
# MuJoCo 2.2.2 (libmujoco-dev): the second engine of the sim-to-sim check (src/mjsim).
find_package(mujoco REQUIRED CONFIG)
find_package(Catch2 2 REQUIRED)
# MPI for `mpirun -np N mtac evaluate` (docs/cluster.md): auto (use OpenMPI when found), on
# (required), off. Without it mtac runs as one process.
set(MTAC_MPI "auto" CACHE STRING "MPI support: auto, on or off")
set(MTAC_HAVE_MPI OFF)
if(NOT MTAC_MPI STREQUAL "off")
  if(MTAC_MPI STREQUAL "on")
    find_package(MPI REQUIRED COMPONENTS C)
  else()
    find_package(MPI COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    set(MTAC_HAVE_MPI ON)
  endif()
endif()
message(STATUS "mtac: MPI support ${MTAC_HAVE_MPI} (MTAC_MPI=${MTAC_MPI})")
# SHA-256 of input artifacts (core/sha256.h): GNU Nettle.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)

# Simbody for src/sim: "release" = the Release build made by scripts/build_simbody.sh (the default;
# `make deps` makes it), "system" = a Simbody found elsewhere (for example Debian's checked
# libsimbody-dev, installed by hand; no longer a dependency). NDEBUG must match the library
# (MTAC_SIMBODY_NDEBUG).
set(MTAC_SIMBODY_RELEASE_PREFIX "/opt/mtac/simbody-3.7-release" CACHE PATH "Release Simbody prefix")
set(MTAC_SIMBODY "auto" CACHE STRING "Simbody to link: release, system or auto (= release)")
set_property(CACHE MTAC_SIMBODY PROPERTY STRINGS auto release system)
set(_mtac_simbody_choice ${MTAC_SIMBODY})
if(_mtac_simbody_choice STREQUAL "auto")
  if(NOT EXISTS ${MTAC_SIMBODY_RELEASE_PREFIX}/.mtac-simbody-release.stamp)
    message(FATAL_ERROR "Release Simbody not found at ${MTAC_SIMBODY_RELEASE_PREFIX}: run `make deps` "
                        "(scripts/build_simbody.sh), or configure with -DMTAC_SIMBODY=system")
  endif()
  set(_mtac_simbody_choice release)
endif()
if(_mtac_simbody_choice STREQUAL "release")
  set(Simbody_DIR ${MTAC_SIMBODY_RELEASE_PREFIX}/lib/cmake/simbody CACHE PATH "" FORCE)
  find_package(Simbody REQUIRED CONFIG)
  set(MTAC_SIMBODY_NDEBUG ON)
else()
  if(Simbody_DIR MATCHES "^${MTAC_SIMBODY_RELEASE_PREFIX}")
    unset(Simbody_DIR CACHE)
  endif()
  find_package(Simbody REQUIRED CONFIG)
  set(MTAC_SIMBODY_NDEBUG OFF)
endif()
message(STATUS "mtac: Simbody ${_mtac_simbody_choice} (${Simbody_ROOT_DIR}), NDEBUG ${MTAC_SIMBODY_NDEBUG}")

# Math libraries (docs/building.md, "Math libraries"): Simbody calls LAPACK and BLAS on the step
# path, and results depend on which implementation runs. Every executable names the reference
# BLAS / LAPACK directories and Simbody's lib/ in DT_RPATH (not RUNPATH): the dynamic linker
# searches DT_RPATH before LD_LIBRARY_PATH and the ld.so cache, for the libraries the executable
# loads and for theirs, so neither Debian's libblas.so.3 alternative (switched by installing
# OpenBLAS) nor LD_LIBRARY_PATH changes the numbers. LD_PRELOAD still would; nothing else does.
set(MTAC_REFERENCE_BLAS_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/blas" CACHE PATH
    "Directory of the reference libblas.so.3 (Debian libblas3)")
set(MTAC_REFERENCE_LAPACK_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/lapack" CACHE PATH
    "Directory of the reference liblapack.so.3 (Debian liblapack3)")
foreach(_lib blas lapack)
  string(TOUPPER ${_lib} _LIB)
  if(NOT EXISTS ${MTAC_REFERENCE_${_LIB}_DIR}/lib${_lib}.so.3)
    message(FATAL_ERROR "reference ${_LIB} not found: ${MTAC_REFERENCE_${_LIB}_DIR}/lib${_lib}.so.3 "
                        "is missing; run `make deps` (installs lib${_lib}3)")
  endif()
endforeach()
set(_mtac_rpath ${MTAC_REFERENCE_LAPACK_DIR} ${MTAC_REFERENCE_BLAS_DIR})
if(_mtac_simbody_choice STREQUAL "release")
  list(PREPEND _mtac_rpath ${MTAC_SIMBODY_RELEASE_PREFIX}/lib)
endif()
set(CMAKE_SKIP_BUILD_RPATH OFF)
set(CMAKE_BUILD_RPATH ${_mtac_rpath})
add_link_options(LINKER:--disable-new-dtags)
message(STATUS "mtac: DT_RPATH ${_mtac_rpath}")

find_package(urdfdom REQUIRED)

# Compile warnings for mtac's own code only.
function(mtac_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()
# Release-only NDEBUG for modules that never include Simbody headers.
function(mtac_ndebug target)
  target_compile_definitions(${target} PRIVATE $<$<CONFIG:Release>:NDEBUG>)
endfunction()

# Build-time version information (git commit and dirty flag), regenerated on every build and
# rewritten only when it changes.
set(MTAC_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(mtac_version_info ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${MTAC_GENERATED_DIR}/version_info.cc
          -DMTAC_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/gen_version.cmake
  BYPRODUCTS ${MTAC_GENERATED_DIR}/version_info.cc
  COMMENT "Embedding git commit")

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
