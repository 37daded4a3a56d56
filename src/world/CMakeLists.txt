# Plain geometry of the arena: depends on nothing internal.
add_library(gremlins_world staircase.cpp)
target_include_directories(gremlins_world PUBLIC ${PROJECT_SOURCE_DIR}/src)
