# The loaders' fuzz target (configured on its own with clang and -DPENDULAR_FUZZ=ON; see run_fuzz.sh).
add_executable(fuzz_loaders fuzz_loaders.cpp)
target_include_directories(fuzz_loaders PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_loaders PRIVATE pendular_config pendular_warnings)
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(fuzz_loaders PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PENDULAR_FUZZ_WORK_DIR="${PROJECT_BINARY_DIR}/fuzz-work")
