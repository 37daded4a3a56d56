# Google Benchmark micro-benchmarks of the event kernel: build/bench/des_bench.
add_executable(des_bench des_bench.cpp)
target_link_libraries(des_bench PRIVATE gremlins_des benchmark::benchmark)
