# The experiment run when `gremlins run` is given no file, embedded at build time.
set(GREMLINS_DEFAULT_EXPERIMENT ${PROJECT_SOURCE_DIR}/experiments/mission.json)
file(READ ${GREMLINS_DEFAULT_EXPERIMENT} GREMLINS_DEFAULT_EXPERIMENT_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GREMLINS_DEFAULT_EXPERIMENT})
configure_file(default_experiment.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_experiment.hpp @ONLY)

add_executable(gremlins gremlins.cpp describe.cpp help.cpp)
target_include_directories(gremlins PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(gremlins PRIVATE gremlins_sim gremlins_replay Boost::program_options)
if(TARGET gremlins_cluster)
  target_link_libraries(gremlins PRIVATE gremlins_cluster)
  target_compile_definitions(gremlins PRIVATE GREMLINS_HAVE_MPI=1)
endif()
