# The command-line program, on top of every other target.
add_executable(pendular
  main.cpp
  bench_command.cpp
  bed_cache.cpp
  capillary_command.cpp
  run_command.cpp
  theory_command.cpp
  analyze_command.cpp
  validate_command.cpp
  reproduce_command.cpp
  render_command.cpp
  plan_command.cpp
  mpi_session.cpp
  openmp_wait.cpp
  project_root.cpp
)
target_link_libraries(pendular PRIVATE pendular_experiments pendular_report pendular_validation pendular_render pendular_engine CLI11::CLI11 fmt::fmt
  pendular_warnings)
target_compile_definitions(pendular PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PENDULAR_VERSION="${PROJECT_VERSION}")
# The program lands at build/pendular whatever the generator.
set_target_properties(pendular PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# --mpi (cases over MPI ranks) when Debian's OpenMPI development files are installed.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_compile_definitions(pendular PRIVATE PENDULAR_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)  # the C API only
  target_link_libraries(pendular PRIVATE MPI::MPI_C)
  message(STATUS "pendular: --mpi enabled (${MPI_C_LIBRARIES})")
else()
  message(STATUS "pendular: --mpi disabled (no MPI found; apt-get install libopenmpi-dev)")
endif()
set(PENDULAR_MPI_FOUND ${MPI_C_FOUND} PARENT_SCOPE)
