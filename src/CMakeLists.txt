# Modules in dependency order: core <- terrain <- sim <- env <- rl <- stages <- cli.
# (rl's networks and PPO do not depend on sim or env; env adapts to rl's interface.)
foreach(module core terrain sim env rl hrl eval stages bench cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
