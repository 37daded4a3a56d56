# Sweeps across MPI ranks: built only when Boost.MPI is available.
add_library(gremlins_cluster mpi_sweep.cpp)
target_include_directories(gremlins_cluster PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gremlins_cluster PUBLIC gremlins_sim PRIVATE Boost::mpi Boost::serialization)
