# The orchestrator, the results store and the command-line program.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Git QUIET)
set(PENDULAR_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE PENDULAR_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

# Writing without following links: below both the store and the renderer, so a target of its own.
add_library(pendular_safe_files store/safe_files.cpp)
target_include_directories(pendular_safe_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_safe_files PRIVATE pendular_warnings)

add_library(pendular_experiments
  manifest.cpp
  orchestrator.cpp
  store/hdf5_file.cpp
  store/state_io.cpp
  store/snapshot_scene.cpp
  store/output_lock.cpp
)
target_include_directories(pendular_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_experiments PUBLIC pendular_materials pendular_safe_files hdf5::hdf5 fmt::fmt PRIVATE pendular_warnings)
# Recorded in every result file (revision at configure time).
target_compile_definitions(pendular_experiments PRIVATE
  PENDULAR_GIT_REVISION="${PENDULAR_GIT_REVISION}"
  PENDULAR_BUILD_FLAGS="${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} native=${PENDULAR_NATIVE}")

add_executable(pendular
  cli/main.cpp
  cli/bench_command.cpp
  cli/bed_cache.cpp
  cli/capillary_command.cpp
  cli/run_command.cpp
  cli/theory_command.cpp
  cli/analyze_command.cpp
  cli/validate_command.cpp
  cli/reproduce_command.cpp
  cli/render_command.cpp
  cli/mpi_session.cpp
)
target_link_libraries(pendular PRIVATE pendular_experiments pendular_validation pendular_render pendular_engine CLI11::CLI11 fmt::fmt
  pendular_warnings)
target_compile_definitions(pendular PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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
