cmake_minimum_required(VERSION 3.20)
project(gremlins VERSION 0.1.0 DESCRIPTION "Discrete-event simulator of the Gremlins robots" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GREMLINS_WERROR "Treat compiler warnings as errors" ON)
option(GREMLINS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GREMLINS_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(GREMLINS_TESTS "Build the GoogleTest suite" ON)
# libFuzzer targets (fuzz/, docs/fuzzing.md): needs clang++; instruments the whole build
# for coverage, ASan and UBSan. scripts/fuzz.sh configures it in build-fuzz/.
option(GREMLINS_FUZZ "Build the libFuzzer targets (clang only)" OFF)

add_compile_options(-Wall -Wextra)
if(GREMLINS_WERROR)
  add_compile_options(-Werror)
endif()
if(GREMLINS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GREMLINS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GREMLINS_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SUNDIALS 6 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# Sweeps across machines need Boost.MPI (Debian: libboost-mpi-dev, openmpi-bin).
option(GREMLINS_MPI "Build MPI sweeps if Boost.MPI is found" ON)
if(GREMLINS_MPI)
  find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
  if(TARGET Boost::mpi)
    message(STATUS "Boost.MPI found: MPI sweeps enabled")
  else()
    message(STATUS "Boost.MPI not found: sweeps run on local threads only")
  endif()
endif()

# Version and `git describe`, recorded in every result document's "build" field:
# src/sim writes build_info.hpp with cmake/build_info.cmake, at configure time and at
# every build.
find_package(Git QUIET)

add_subdirectory(src)
add_subdirectory(apps)
if(GREMLINS_FUZZ)
  add_subdirectory(fuzz)
endif()

if(GREMLINS_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GREMLINS_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: micro-benchmarks not built")
  endif()
endif()
