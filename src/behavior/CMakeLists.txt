# ALLIANCE: motivational behaviours, behaviour classes, the ideal broadcast medium.
# Reaches the radio only through the Comms interface (comms.hpp).
add_library(gremlins_behavior task_table.cpp motivation.cpp controller.cpp ideal_medium.cpp
            gait_table.cpp gait_executor.cpp)
gremlins_layer(gremlins_behavior behavior)
target_link_libraries(gremlins_behavior PUBLIC gremlins_des)
