# libFuzzer targets, one per parser (docs/fuzzing.md). Built only with -DGREMLINS_FUZZ=ON
# and clang++; each links libFuzzer's main (-fsanitize=fuzzer) over the instrumented
# libraries.
function(gremlins_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gremlins_sim)
  target_compile_definitions(${name} PRIVATE
                             GREMLINS_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/experiments")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

gremlins_fuzzer(fuzz_experiment)
gremlins_fuzzer(fuzz_sweep)
gremlins_fuzzer(fuzz_mac_decode)
gremlins_fuzzer(fuzz_deframer)
gremlins_fuzzer(fuzz_uart)
gremlins_fuzzer(fuzz_gait)
gremlins_fuzzer(fuzz_alliance)
