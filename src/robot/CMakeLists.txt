add_library(gremlins_robot ode_solver.cpp sundials_ops.cpp dc_motor.cpp nimh_battery.cpp scissor_lift.cpp body.cpp
            distribution.cpp chain_plant.cpp drive_plant.cpp ir_latch.cpp)
gremlins_layer(gremlins_robot robot)
# robot -> world: the climbing chain's contacts are with the staircase geometry (plain
# geometry, no further dependencies).
target_link_libraries(gremlins_robot PUBLIC gremlins_des gremlins_world PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixband_shared
                      SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolband_shared
                      SUNDIALS::sunmatrixsparse_shared SUNDIALS::sunlinsolklu_shared)
# The vector operations must round as the SUNDIALS library's do (robot/sundials_ops.hpp):
# no fused multiply-add contraction, whatever the target.
set_source_files_properties(sundials_ops.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
