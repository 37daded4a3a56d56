include(GoogleTest)
# A test binary that links `lib` (a layer) and GoogleTest only, so it sees the headers of
# that layer and the layers below it, as the layer's own code does.
function(gremlins_layer_test name lib)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${lib} GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
function(gremlins_test name)
  gremlins_layer_test(${name} gremlins_sim ${ARGN})
endfunction()

gremlins_test(des_tests
  des/time_test.cpp
  des/handler_test.cpp
  des/event_queue_test.cpp
  des/simulator_test.cpp
  des/random_streams_test.cpp
  des/page_buffer_test.cpp
  des/run_budget_test.cpp
  des/progress_test.cpp)

gremlins_test(sim_tests
  sim/schema_test.cpp
  sim/experiment_spec_test.cpp
  sim/runner_test.cpp
  sim/run_timer_test.cpp
  sim/parallel_for_test.cpp
  sim/atomic_file_test.cpp
  sim/statistics_test.cpp
  sim/sweep_test.cpp
  sim/alliance_experiments_test.cpp
  sim/alliance_world_test.cpp
  sim/design_test.cpp
  sim/sensitivity_test.cpp
  sim/morris_test.cpp
  sim/sweep_screening_test.cpp
  sim/phy_params_test.cpp
  sim/mac_team_test.cpp
  sim/mac_series_test.cpp
  sim/config_error_test.cpp
  sim/fuzz_regressions_test.cpp
  sim/mission_test.cpp
  sim/registry_test.cpp)

gremlins_layer_test(replay_tests gremlins_replay
  replay/replay_pack_test.cpp
  replay/replay_page_test.cpp)

gremlins_test(robot_tests
  robot/ode_solver_test.cpp
  robot/dc_motor_test.cpp
  robot/nimh_battery_test.cpp
  robot/scissor_lift_test.cpp
  robot/chain_plant_test.cpp
  robot/climb_trials_scenario_test.cpp
  robot/distribution_test.cpp
  robot/robot_params_test.cpp
  robot/climb_validation_scenario_test.cpp)

# The mission layer without sim: no JSON, no experiment framework.
gremlins_layer_test(mission_tests gremlins_mission
  mission/climb_trial_test.cpp
  mission/climb_validation_test.cpp
  mission/class_occupancy_test.cpp
  mission/alliance_takeover_test.cpp
  mission/alliance_tasks_test.cpp
  mission/sensor_models_test.cpp
  mission/table_test.cpp
  mission/medium_test.cpp
  mission/search_policy_test.cpp
  mission/world_shortcuts_test.cpp
  mission/observed_climb_test.cpp
  mission/reuse_claims_test.cpp)

gremlins_test(world_tests
  world/staircase_test.cpp
  world/geometry_test.cpp
  world/motion_segment_test.cpp
  world/pose_thinning_test.cpp
  world/footprint_test.cpp
  world/arena_test.cpp
  world/spatial_grid_test.cpp
  world/optics_test.cpp
  world/centre_cone_test.cpp
  world/crossing_test.cpp
  world/docking_test.cpp
  world/world_test.cpp
  world/drive_plant_test.cpp
  world/ir_latch_test.cpp
  world/world_params_test.cpp
  world/world_shortcuts_test.cpp)

# Whole-program tests of the gremlins command line.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:gremlins>
         ${PROJECT_SOURCE_DIR})

gremlins_test(phy_tests
  phy/acquire_shortcut_test.cpp
  phy/bit_vector_test.cpp
  phy/clean_decode_test.cpp
  phy/channel_test.cpp
  phy/data_slicer_test.cpp
  phy/framing_test.cpp
  phy/path_loss_test.cpp
  phy/slicer_track_test.cpp
  phy/transceiver_test.cpp
  phy/uart_receiver_test.cpp)
add_test(NAME sweep_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_test.sh
         $<TARGET_FILE:gremlins> ${PROJECT_SOURCE_DIR})

gremlins_test(mac_tests
  mac/messages_test.cpp
  mac/slot_timing_test.cpp
  mac/fake_radio_test.cpp
  mac/mac_test.cpp
  mac/phy_team_test.cpp
  mac/team_test.cpp
  mac/team_series_test.cpp
  mac/join_bursts_test.cpp)

gremlins_test(behavior_tests
  behavior/task_table_test.cpp
  behavior/motivation_test.cpp
  behavior/controller_test.cpp
  behavior/event_driven_test.cpp
  behavior/key_set_test.cpp
  behavior/ideal_medium_test.cpp
  behavior/mission_fsm_test.cpp
  behavior/docking_align_test.cpp
  behavior/docking_approach_test.cpp
  behavior/navigate_to_rear_test.cpp
  behavior/rear_route_test.cpp
  behavior/determine_relative_position_test.cpp
  behavior/find_leader_methodical_test.cpp
  behavior/find_leader_wander_test.cpp
  behavior/leader_test.cpp
  behavior/navigate_sweep_test.cpp
  behavior/gait_table_test.cpp
  behavior/gait_executor_test.cpp)

# The layer graph is enforced: a header of a layer not on the link line is not found.
# Each LAYER:SEEN pair below is an arrow that must not exist. For each one a probe is
# generated, ${build}/tests/layering/LAYER_includes_SEEN.cpp, which includes one header of
# SEEN (layering_header_SEEN) and is compiled as an object library linking gremlins_LAYER
# only (not part of `all`); the test layering_LAYER_includes_SEEN_fails builds it and
# passes only if the compiler reports that header as not found.
# A system header cannot be probed this way: <nlohmann/json.hpp> is found in /usr/include
# whatever a target links, so "mission has no JSON" is probed through sim (sim/json.hpp is
# the project's one door to nlohmann) and by the source scan layering_no_json_below_sim.
set(layering_header_des des/simulator.hpp)
set(layering_header_phy phy/channel.hpp)
set(layering_header_mac mac/mac.hpp)
set(layering_header_robot robot/chain_plant.hpp)
set(layering_header_world world/world.hpp)
set(layering_header_behavior behavior/gait_executor.hpp)
set(layering_header_mission mission/mission.hpp)
set(layering_header_analysis analysis/statistics.hpp)
set(layering_header_sim sim/json.hpp)
set(layering_forbidden
    des:phy des:mac des:robot des:world des:behavior des:mission des:sim
    phy:mac phy:mission phy:sim
    mac:behavior mac:mission mac:sim
    world:robot world:mission world:sim
    robot:behavior robot:mission robot:sim
    behavior:mac behavior:robot behavior:mission behavior:sim
    mission:sim mission:analysis
    analysis:sim)
foreach(pair IN LISTS layering_forbidden)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 layer)
  list(GET parts 1 seen)
  set(header ${layering_header_${seen}})
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${header})
    message(FATAL_ERROR "layering probe ${pair}: src/${header} does not exist")
  endif()
  set(probe ${layer}_includes_${seen})
  string(CONCAT text
         "// Generated by tests/CMakeLists.txt (layering_forbidden): must NOT compile.\n"
         "// ${layer} does not depend on ${seen}, so no header of ${seen} is visible to it.\n"
         "#include \"${header}\"\n")
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layering/${probe}.cpp CONTENT "${text}" @ONLY)
  add_library(layering_${probe} OBJECT EXCLUDE_FROM_ALL
              ${CMAKE_CURRENT_BINARY_DIR}/layering/${probe}.cpp)
  target_link_libraries(layering_${probe} PRIVATE gremlins_${layer})
  add_test(NAME layering_${probe}_fails
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${probe})
  string(REPLACE "." "\\." header_re ${header})
  # One probe build at a time: they share the build tree.
  set_tests_properties(layering_${probe}_fails PROPERTIES
                       PASS_REGULAR_EXPRESSION "${header_re}: No such file"
                       RESOURCE_LOCK layering_probes)
endforeach()
# No source below sim names nlohmann (see above).
add_test(NAME layering_no_json_below_sim
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/src
                 -DLAYERS=des,phy,mac,robot,world,behavior,mission,analysis
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/no_json_below_sim.cmake)

# The code-shape limits of src/ (scripts/house_shape.py: file and function lengths, the
# share of src/sim).
add_test(NAME house_shape
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/house_shape.py ${PROJECT_SOURCE_DIR})

add_test(NAME sensitivity_openturns_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sensitivity_openturns_test.py
                 $<TARGET_FILE:gremlins>)

# The HTML replay in headless Chromium (skipped when chromium is not installed).
add_test(NAME replay_browser_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay/browser_test.py
                 $<TARGET_FILE:gremlins> ${PROJECT_SOURCE_DIR} --out ${CMAKE_BINARY_DIR}/replay-test)
set_tests_properties(replay_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The Python package python/gremlins (docs/python.md); skipped when pandas is missing.
add_test(NAME python_package_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/package_test.py
                 $<TARGET_FILE:gremlins> ${PROJECT_SOURCE_DIR})
set_tests_properties(python_package_test PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME plots_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/plots_test.py
                                 $<TARGET_FILE:gremlins> ${PROJECT_SOURCE_DIR})
# docs/figures against the documents: every block of numbers equals the table
# scripts/figures.sh wrote beside its figure, and every file there is one it writes (no runs).
add_test(NAME figures_check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/figures.sh --check)

# The golden-output corpus (tests/golden/README.md): every shipped kind's small case, its
# whole result document and trace, and `describe` of every kind, against tests/golden/expected.
add_test(NAME golden_tests
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py
                 --bin $<TARGET_FILE:gremlins> --root ${CMAKE_CURRENT_SOURCE_DIR}/golden --jobs 2)
set_tests_properties(golden_tests PROPERTIES TIMEOUT 900)
