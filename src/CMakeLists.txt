# One library per layer; target_link_libraries below is the layer graph, so a wrong
# dependency arrow is a link (or include) error.
add_subdirectory(des)
add_subdirectory(sim)
