# mtac::mjsim: MuJoCo 2.2.2 (Debian's libmujoco-dev) as a second engine for the sim-to-sim check
# (docs/simulation.md, "MuJoCo"): the robot as MJCF generated from mtac's RobotModel, the terrain
# as a fine height field of the previous work's collision mesh, mtac's drive law around mj_step;
# and the engines by name (engine.cc).
add_library(mtac_mjsim STATIC
  engine.cc
  mjcf.cc
  mjcf_terrain.cc
  mujoco_model.cc
  mujoco_physics.cc
  mujoco_robot.cc)
target_link_libraries(mtac_mjsim PUBLIC mtac_core mtac_terrain mtac_sim mujoco::mujoco)
mtac_warnings(mtac_mjsim)
