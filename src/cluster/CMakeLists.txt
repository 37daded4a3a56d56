# Sweeps across MPI ranks: built only when Boost.MPI is available.
add_library(gremlins_cluster mpi_sweep.cpp)
gremlins_layer(gremlins_cluster cluster)
target_link_libraries(gremlins_cluster PUBLIC gremlins_sim PRIVATE Boost::mpi Boost::serialization)
