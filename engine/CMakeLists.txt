# The DEM core: depends on Eigen (and the compiler's OpenMP) only.
add_library(pendular_engine
  particles.cpp
  bridges.cpp
  neighbors.cpp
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
