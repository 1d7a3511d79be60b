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
# of the thread count). The vector width is the CPU's call (tests/bench/README.md, "One width a
# loop"): on an Intel Xeon with AVX-512 512-bit vectors ran the kernels 1.10-1.18x faster than 256;
# on an AMD EPYC 256 ran the viscous law's pair loop, the walls and the integration faster and 512
# the spring law's pair loops, so the files default to 256 on AMD CPUs, 512 elsewhere, and the
# spring law's loops have their own width. Without AVX-512 the settings change nothing. Bits do not
# depend on them. Clang (the sanitizer build of the fuzzer) may decline the simd loops; that build
# does not need speed.
set(default_vector_width 512)
if(EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo cpu_vendor REGEX "^vendor_id" LIMIT_COUNT 1)
  if(cpu_vendor MATCHES "AuthenticAMD")
    set(default_vector_width 256)
  endif()
endif()
set(PENDULAR_VECTOR_WIDTH ${default_vector_width} CACHE STRING
  "Preferred vector width of the engine's kernels in bits (256 or 512; by default 256 on AMD CPUs, 512 elsewhere)")
set(PENDULAR_SPRING_VECTOR_WIDTH 512 CACHE STRING
  "Preferred vector width of the spring law's pair loops in bits (256 or 512)")
foreach(width_option PENDULAR_VECTOR_WIDTH PENDULAR_SPRING_VECTOR_WIDTH)
  set_property(CACHE ${width_option} PROPERTY STRINGS 256 512)
  if(NOT ${width_option} MATCHES "^(256|512)$")
    message(FATAL_ERROR "${width_option} must be 256 or 512, not '${${width_option}}'")
  endif()
endforeach()
set_source_files_properties(pair_kernel.cpp PROPERTIES COMPILE_DEFINITIONS
  "PENDULAR_SPRING_VECTOR_WIDTH=${PENDULAR_SPRING_VECTOR_WIDTH}")
set_source_files_properties(pair_kernel.cpp wall_kernel.cpp integration.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-ffp-contract=off;-mprefer-vector-width=${PENDULAR_VECTOR_WIDTH};$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
