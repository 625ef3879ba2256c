# Modules in dependency order (README, "Layout"):
#   core <- terrain <- sim <- mjsim <- env <- rl <- policy <- eval <- hrl <- deploy <- view <- report <- stages <- bench <- cli
# (rl's networks and PPO do not depend on sim or env; env adapts to rl's interface.)
foreach(module core terrain sim mjsim env rl policy eval hrl deploy view report stages bench cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
