# The command-line program; later the orchestrator and the results store live here too.
add_executable(pendular
  cli/main.cpp
  cli/bench_command.cpp
  cli/bed_cache.cpp
  cli/capillary_command.cpp
)
target_link_libraries(pendular PRIVATE pendular_engine CLI11::CLI11 fmt::fmt pendular_warnings)
# The program lands at build/pendular whatever the generator.
set_target_properties(pendular PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
