add_library(gremlins_robot ode_solver.cpp)
target_include_directories(gremlins_robot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gremlins_robot PUBLIC gremlins_des PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixband_shared
                      SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolband_shared)
