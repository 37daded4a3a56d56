add_library(gremlins_des simulator.cpp)
target_include_directories(gremlins_des PUBLIC ${PROJECT_SOURCE_DIR}/src)
