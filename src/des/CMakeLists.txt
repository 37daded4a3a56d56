add_library(gremlins_des simulator.cpp run_budget.cpp progress.cpp cpu_clock.cpp)
gremlins_layer(gremlins_des des)
