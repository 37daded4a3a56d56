# The Gremlin system assembled: the robots' sensors and actuators over the world and the
# drive plant, the ALLIANCE media and the MAC adapter, the faults, the scripted moves, the
# docking log, the climbing trial and the mission itself. Below sim: no JSON, no
# experiment framework.
add_library(gremlins_mission INTERFACE)
set(root ${PROJECT_BINARY_DIR}/layers/mission)
file(MAKE_DIRECTORY ${root})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/mission SYMBOLIC)
target_include_directories(gremlins_mission INTERFACE ${root})
target_link_libraries(gremlins_mission INTERFACE gremlins_des gremlins_phy gremlins_mac gremlins_world
                      gremlins_robot gremlins_behavior)
