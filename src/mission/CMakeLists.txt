# The Gremlin system assembled from the layers below it: the robots' sensors and actuators
# over the world and the drive plant, the ALLIANCE media and the MAC adapter, the faults,
# the scripted moves, the docking log, the climbing trial (the chain plant of robot wired
# to the gait executor of behavior) with its validation against table C.1, the mission
# itself and the ALLIANCE scenarios (takeover, task allocation). Below sim: no JSON, no
# experiment framework.
add_library(gremlins_mission
  team_rules.cpp
  overrides.cpp
  climb/climb_trial.cpp
  climb/climb_faults.cpp
  climb/climb_outcome.cpp
  climb/climb_watchdog.cpp
  climb/climb_validation.cpp
  climb/table_c1_validation.cpp
  alliance/alliance_takeover.cpp
  alliance/alliance_tasks.cpp
  table.cpp sensor_models.cpp medium.cpp robot_io.cpp world_driver.cpp scripts.cpp
  docking.cpp faults.cpp climbing.cpp mission.cpp)
gremlins_layer(gremlins_mission mission)
target_link_libraries(gremlins_mission PUBLIC gremlins_des gremlins_phy gremlins_mac gremlins_world
                      gremlins_robot gremlins_behavior)
