# Plain geometry of the arena: depends on nothing internal.
add_library(gremlins_world staircase.cpp)
gremlins_layer(gremlins_world world)
