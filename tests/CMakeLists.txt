include(GoogleTest)
function(gremlins_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gremlins_sim GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gremlins_test(des_tests
  des/time_test.cpp
  des/handler_test.cpp
  des/event_queue_test.cpp
  des/simulator_test.cpp
  des/random_streams_test.cpp
  des/page_buffer_test.cpp
  des/run_budget_test.cpp)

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
  sim/phy_params_test.cpp
  sim/mac_team_test.cpp
  sim/config_error_test.cpp
  sim/fuzz_regressions_test.cpp
  sim/mission_test.cpp
  sim/registry_test.cpp
  sim/replay_pack_test.cpp
  sim/replay_page_test.cpp)

gremlins_test(robot_tests
  robot/ode_solver_test.cpp
  robot/dc_motor_test.cpp
  robot/nimh_battery_test.cpp
  robot/scissor_lift_test.cpp
  robot/chain_plant_test.cpp
  robot/climb_trials_scenario_test.cpp
  robot/distribution_test.cpp
  robot/robot_params_test.cpp
  robot/climb_validation_test.cpp
  robot/climb_validation_scenario_test.cpp)

gremlins_test(mission_tests
  mission/climb_trial_test.cpp)

gremlins_test(world_tests
  world/staircase_test.cpp
  world/geometry_test.cpp
  world/motion_segment_test.cpp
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
  world/world_params_test.cpp)

# Whole-program tests of the gremlins command line.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:gremlins>
         ${PROJECT_SOURCE_DIR})

gremlins_test(phy_tests
  phy/bit_vector_test.cpp
  phy/channel_test.cpp
  phy/data_slicer_test.cpp
  phy/framing_test.cpp
  phy/path_loss_test.cpp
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
  mac/team_test.cpp)

gremlins_test(behavior_tests
  behavior/task_table_test.cpp
  behavior/motivation_test.cpp
  behavior/controller_test.cpp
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
foreach(probe phy_includes_mac:gremlins_phy behavior_includes_mac:gremlins_behavior
              robot_includes_behavior:gremlins_robot behavior_includes_robot:gremlins_behavior
              mission_includes_sim:gremlins_mission)
  string(REPLACE ":" ";" parts ${probe})
  list(GET parts 0 file)
  list(GET parts 1 lib)
  add_library(layering_${file} OBJECT EXCLUDE_FROM_ALL layering/${file}.cpp)
  target_link_libraries(layering_${file} PRIVATE ${lib})
  add_test(NAME layering_${file}_fails
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${file})
  set_tests_properties(layering_${file}_fails PROPERTIES
                       PASS_REGULAR_EXPRESSION "[a-z]+/[a-z_]+\\.hpp: No such file")
endforeach()

add_test(NAME sensitivity_openturns_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sensitivity_openturns_test.py
                 $<TARGET_FILE:gremlins>)

# The HTML replay in headless Chromium (skipped when chromium is not installed).
add_test(NAME replay_browser_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay/browser_test.py
                 $<TARGET_FILE:gremlins> ${PROJECT_SOURCE_DIR} --out ${CMAKE_BINARY_DIR}/replay-test)
set_tests_properties(replay_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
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
