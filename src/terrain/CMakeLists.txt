add_library(mtac_terrain STATIC
  collision_mesh.cc
  families.cc
  generators.cc
  heightfield.cc
  layouts.cc
  mesh_raster.cc
  picture.cc
  terrain_config.cc
  terrain_file.cc
  tile_raster.cc)
target_link_libraries(mtac_terrain PUBLIC mtac_core PRIVATE PNG::PNG)
mtac_warnings(mtac_terrain)
mtac_ndebug(mtac_terrain)
