add_library(gremlins_des simulator.cpp)
gremlins_layer(gremlins_des des)
