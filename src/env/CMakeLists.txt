# mtac::env. mtac_env_api: the header-only vectorised-environment interface that rl trains against
# (no Simbody). The Simbody locomotion environment library is added to this file separately.
add_library(mtac_env_api INTERFACE)
target_include_directories(mtac_env_api INTERFACE ${CMAKE_SOURCE_DIR}/src)
