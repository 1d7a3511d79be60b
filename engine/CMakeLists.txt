# The DEM core: depends on Eigen (and the compiler's OpenMP) only.
add_library(pendular_engine
  particles.cpp
  bridges.cpp
  neighbors.cpp
  pair_kernel.cpp
  wall_kernel.cpp
  wall_contacts.cpp
  integration.cpp
  grain_shares.cpp
  walls.cpp
  simulation.cpp
  observables.cpp
  scenes/size_distribution.cpp
  scenes/placement.cpp
  scenes/deposition.cpp
  scenes/standard_bed.cpp
  scenes/shear_cell.cpp
)
target_include_directories(pendular_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  pendular_tuning PRIVATE pendular_warnings)
# The pair and wall kernels and the integration loops vectorize only without errno from sqrt, and without
# contracted FMAs their vector bodies and scalar remainders agree bit for bit (results independent
# of the thread count). The vector width is the CPU's call (tests/bench/README.md): 512-bit vectors
# measured 1.10-1.18x faster than 256 on an Intel Xeon with AVX-512, 256 a little faster on an AMD
# EPYC (with an older kernel); without AVX-512 the setting changes nothing. Bits do not depend on it.
# Clang (the sanitizer build of the fuzzer) may decline the simd loops; that build does not need speed.
set(PENDULAR_VECTOR_WIDTH 512 CACHE STRING "Preferred vector width of the engine's kernels in bits (256 or 512)")
set_property(CACHE PENDULAR_VECTOR_WIDTH PROPERTY STRINGS 256 512)
if(NOT PENDULAR_VECTOR_WIDTH MATCHES "^(256|512)$")
  message(FATAL_ERROR "PENDULAR_VECTOR_WIDTH must be 256 or 512, not '${PENDULAR_VECTOR_WIDTH}'")
endif()
set_source_files_properties(pair_kernel.cpp wall_kernel.cpp integration.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffp-contract=off;-mprefer-vector-width=${PENDULAR_VECTOR_WIDTH};$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
