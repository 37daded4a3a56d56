# Plain geometry of the arena: depends on nothing internal.
add_library(gremlins_world staircase.cpp geometry.cpp motion_segment.cpp footprint.cpp arena.cpp
            spatial_grid.cpp optics.cpp centre_cone.cpp docking.cpp world.cpp world_sensors.cpp
            pose_thinning.cpp
            world_motion_prediction.cpp world_optical_prediction.cpp world_affected.cpp)
gremlins_layer(gremlins_world world)
