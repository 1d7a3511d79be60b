# The orchestrator: runs a manifest's cases (samples, shears, studies) into the results store.
find_package(Git QUIET)
set(PENDULAR_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE PENDULAR_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()

add_library(pendular_experiments orchestrator.cpp run_context.cpp job_slots.cpp sample_cache.cpp case_runner.cpp plan.cpp
  kinds/kinds.cpp kinds/shear.cpp kinds/capillary_law.cpp kinds/bond_attribution.cpp kinds/analysis.cpp
  kinds/stability.cpp kinds/speed_accuracy.cpp)
target_include_directories(pendular_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pendular_experiments PUBLIC pendular_config pendular_store fmt::fmt PRIVATE pendular_warnings)
# Recorded in every result file (revision at configure time).
target_compile_definitions(pendular_experiments PRIVATE
  PENDULAR_GIT_REVISION="${PENDULAR_GIT_REVISION}"
  PENDULAR_BUILD_FLAGS="${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} native=${PENDULAR_NATIVE}")

