# build_info.hpp: written at configure time and refreshed at every build (the commit of
# an incremental build would otherwise be the one CMake last configured at).
set(_build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_info.hpp)
set(_build_info_args -DIN=${CMAKE_CURRENT_SOURCE_DIR}/build_info.hpp.in -DOUT=${_build_info}
    -DSRC=${CMAKE_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE} -DPROJECT_VERSION=${PROJECT_VERSION}
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_info_args})
add_custom_target(gremlins_build_info
  COMMAND ${CMAKE_COMMAND} ${_build_info_args}
  BYPRODUCTS ${_build_info}
  VERBATIM)
add_library(gremlins_sim
  atomic_file.cpp
  config_error.cpp
  experiment_spec.cpp
  registry.cpp
  run_timer.cpp
  runner.cpp
  schema.cpp
  statistics.cpp
  sweep.cpp
  sweep_spec.cpp
  sweep_arms.cpp
  sweep_links.cpp
  experiments/phold.cpp
  experiments/phy_params.cpp
  experiments/uart_sync.cpp
  experiments/link.cpp
  experiments/phy_throughput.cpp)
gremlins_layer(gremlins_sim sim)
target_include_directories(gremlins_sim PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(gremlins_sim gremlins_build_info)
target_link_libraries(gremlins_sim PUBLIC gremlins_des gremlins_analysis gremlins_phy gremlins_robot nlohmann_json::nlohmann_json)
target_sources(gremlins_sim PRIVATE experiments/robot_params.cpp experiments/motor_step.cpp
               experiments/battery_discharge.cpp experiments/climb.cpp
               experiments/climb_trials.cpp)
target_link_libraries(gremlins_sim PUBLIC gremlins_world)
target_link_libraries(gremlins_sim PUBLIC gremlins_mac gremlins_behavior gremlins_mission)
target_sources(gremlins_sim PRIVATE experiments/mac_params.cpp experiments/mac_team_params.cpp
               experiments/mac_series.cpp
               experiments/election.cpp
               experiments/world_params.cpp
               experiments/failure_detection.cpp experiments/frame.cpp)
target_sources(gremlins_sim PRIVATE experiments/mission_params.cpp experiments/mission_json.cpp
               experiments/mission_trace.cpp
               experiments/mission.cpp)
target_sources(gremlins_sim PRIVATE trace.cpp alliance_trace.cpp experiments/alliance_params.cpp
               experiments/alliance_world.cpp experiments/alliance_takeover.cpp
               experiments/alliance_tasks.cpp)
target_sources(gremlins_sim PRIVATE design.cpp sensitivity.cpp experiments/ishigami.cpp)
target_sources(gremlins_sim PRIVATE sweep_morris.cpp sweep_analysis.cpp)
