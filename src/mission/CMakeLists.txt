# The Gremlin system assembled from the layers below it: the climbing trial (the chain
# plant of robot wired to the gait executor of behavior). Below sim: no JSON, no
# experiment framework.
add_library(gremlins_mission
  climb/climb_trial.cpp
  climb/climb_faults.cpp
  climb/climb_outcome.cpp)
gremlins_layer(gremlins_mission mission)
target_link_libraries(gremlins_mission PUBLIC gremlins_des gremlins_phy gremlins_mac gremlins_world
                      gremlins_robot gremlins_behavior)
