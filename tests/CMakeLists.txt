include(Catch)
add_library(mtac_test_main STATIC catch_main.cc)
target_link_libraries(mtac_test_main PUBLIC Catch2::Catch2)
