add_library(mtac_stages STATIC terrain_stage.cc)
target_link_libraries(mtac_stages PUBLIC mtac_terrain)
mtac_warnings(mtac_stages)
