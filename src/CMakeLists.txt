# One library per layer; target_link_libraries in each folder is the layer graph, so a
# wrong dependency arrow is a build error: each layer exposes only its own headers.
# ${build}/layers/NAME/NAME is a link to src/NAME and ${build}/layers/NAME is the layer's
# only public include directory, so `#include "mac/mac.hpp"` compiles in a layer only if
# that layer links gremlins_mac (directly or through a layer it links).
function(gremlins_layer target name)
  set(root ${PROJECT_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

add_subdirectory(des)
add_subdirectory(phy)
add_subdirectory(mac)
add_subdirectory(robot)
add_subdirectory(world)
add_subdirectory(behavior)
add_subdirectory(mission)
add_subdirectory(analysis)
add_subdirectory(sim)
add_subdirectory(replay)
if(TARGET Boost::mpi)
  add_subdirectory(cluster)
endif()
