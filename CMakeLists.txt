cmake_minimum_required(VERSION 3.25)
project(pendular VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compile

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PENDULAR_NATIVE "Tune for the building machine's CPU (-march=native)" ON)
option(PENDULAR_WERROR "Treat warnings in project code as errors" ON)
# A separate configuration (clang) that builds only the loaders' libFuzzer target: tests/fuzz/run_fuzz.sh.
option(PENDULAR_FUZZ "Build only the libFuzzer target of the card and manifest loaders (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# Warnings apply to project targets only, never to the Debian headers (pulled in as SYSTEM).
add_library(pendular_warnings INTERFACE)
target_compile_options(pendular_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${PENDULAR_WERROR}>:-Werror>)
add_library(pendular_tuning INTERFACE)
if(PENDULAR_NATIVE)
  target_compile_options(pendular_tuning INTERFACE -march=native)
endif()

if(PENDULAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PENDULAR_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
endif()

# One way, bottom to top (scripts/check_layers.sh fails the tests when an include runs back up).
add_subdirectory(engine)
add_subdirectory(config)
if(PENDULAR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(store)
add_subdirectory(experiments)
add_subdirectory(validation)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
