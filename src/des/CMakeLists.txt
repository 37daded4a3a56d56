add_library(gremlins_des simulator.cpp run_budget.cpp)
gremlins_layer(gremlins_des des)
