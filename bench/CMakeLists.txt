# Google Benchmark micro-benchmarks of the event kernel: build/bench/des_bench.
add_executable(des_bench des_bench.cpp)
target_link_libraries(des_bench PRIVATE gremlins_des benchmark::benchmark)
# CVODE vs Boost.Odeint on the nominal climb: build/bench/odeint_compare.
add_executable(odeint_compare odeint_compare.cpp)
target_link_libraries(odeint_compare PRIVATE gremlins_mission Boost::headers)
# The behaviour layer at scale (1000 robots x 8 sets at 10 Hz): build/bench/alliance_bench.
add_executable(alliance_bench alliance_bench.cpp)
target_link_libraries(alliance_bench PRIVATE gremlins_behavior)
# Per-robot cost of the docking world at 3, 100 and 1000 robots: build/bench/world_bench.
add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE gremlins_world gremlins_robot benchmark::benchmark)
# Cost of one trace line (format + write) with sim::TraceWriter: build/bench/trace_bench.
add_executable(trace_bench trace_bench.cpp)
target_link_libraries(trace_bench PRIVATE gremlins_sim benchmark::benchmark)
