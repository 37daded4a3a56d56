# One library per layer; target_link_libraries in each folder is the layer graph, so a
# wrong dependency arrow is a build error.
add_subdirectory(des)
add_subdirectory(phy)
add_subdirectory(mac)
add_subdirectory(robot)
add_subdirectory(world)
add_subdirectory(behavior)
add_subdirectory(sim)
if(TARGET Boost::mpi)
  add_subdirectory(cluster)
endif()
