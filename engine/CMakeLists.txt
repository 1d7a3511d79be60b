# The DEM core: depends on Eigen (and the compiler's OpenMP) only.
add_library(pendular_engine
  particles.cpp
  bridges.cpp
  neighbors.cpp
  pair_kernel.cpp
  wall_kernel.cpp
  integration.cpp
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
# of the thread count). 256-bit vectors measured a little faster than 512 here (tests/bench/README.md).
# Clang (the sanitizer build of the fuzzer) may decline the simd loops; that build does not need speed.
set_source_files_properties(pair_kernel.cpp wall_kernel.cpp integration.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffp-contract=off;-mprefer-vector-width=256;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
