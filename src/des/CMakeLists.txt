add_library(gremlins_des simulator.cpp run_budget.cpp)
target_include_directories(gremlins_des PUBLIC ${PROJECT_SOURCE_DIR}/src)
