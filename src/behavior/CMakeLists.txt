# ALLIANCE: motivational behaviours, behaviour classes, the ideal broadcast medium; the
# mission's eight behaviour sets (one file each, named after the set) and its FSM; the
# gait executor of the climb. Reaches the radio only through the Comms interface
# (comms.hpp), the robot and the world only through MissionSensors / MissionActuators and
# the chain only through GaitPlant.
add_library(gremlins_behavior task_table.cpp motivation.cpp controller.cpp controller_events.cpp ideal_medium.cpp
  mission_set.cpp mission_fsm.cpp leader.cpp find_leader_methodical.cpp find_leader_wander.cpp
  determine_relative_position.cpp navigate_to_rear.cpp navigate_sweep.cpp rear_route.cpp docking_approach.cpp docking_align.cpp
  perform_dock.cpp gait_table.cpp gait_executor.cpp alliance_team.cpp)
gremlins_layer(gremlins_behavior behavior)
target_link_libraries(gremlins_behavior PUBLIC gremlins_des)
