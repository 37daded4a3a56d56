add_library(gremlins_des simulator.cpp run_budget.cpp progress.cpp)
gremlins_layer(gremlins_des des)
