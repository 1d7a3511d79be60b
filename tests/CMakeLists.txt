find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(pendular_catch_main OBJECT catch_main.cpp)
target_link_libraries(pendular_catch_main PUBLIC Catch2::Catch2)

add_executable(engine_tests
  engine/test_contact_law.cpp
  engine/test_collisions.cpp
  engine/test_energy.cpp
  engine/test_rolling.cpp
  engine/test_tangential.cpp
  engine/test_tangential_stability.cpp
  engine/test_tangential_energy.cpp

  engine/test_neighbors.cpp
  engine/test_walls.cpp
  engine/test_determinism.cpp
  engine/test_capillary_law.cpp
  engine/test_bridges.cpp
  engine/test_pair_kernel.cpp
  engine/test_grain_shares.cpp
  engine/test_wall_kernel.cpp
)
target_link_libraries(engine_tests PRIVATE pendular_catch_main pendular_engine Catch2::Catch2 pendular_warnings)
# Passive waiting: ctest runs tests side by side, and spinning OpenMP threads would starve each other.
# Labels: unit (hand-derived values and invariants, a minute in all: ctest -L unit), lab (the tiny
# cell end to end), cli (the program as a user drives it), fuzz (the loaders' fuzzer).
catch_discover_tests(engine_tests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS unit)

add_executable(lab_tests
  materials/test_cards.cpp
  experiments/test_manifest.cpp
  experiments/test_tiny_cell.cpp
  experiments/test_preparation.cpp
  experiments/test_store_integrity.cpp
  experiments/test_kinds.cpp
  experiments/test_job_slots.cpp
  experiments/test_study.cpp
  experiments/test_plan.cpp
  validation/test_cohesion_model.cpp
  validation/test_fits.cpp
  validation/test_checker.cpp
  validation/test_force_pdf.cpp
  validation/test_fabric.cpp
  validation/test_young_laplace.cpp
  report/test_report_model.cpp
)
target_link_libraries(lab_tests PRIVATE pendular_catch_main pendular_experiments pendular_report pendular_validation Catch2::Catch2
  pendular_warnings)
target_compile_definitions(lab_tests PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(lab_tests TEST_SPEC "[lab]" PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS lab)
catch_discover_tests(lab_tests TEST_SPEC "~[lab]" PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS unit)

# The program's own pieces that stand alone (the bench's bed cache), tested without the program.
add_executable(cli_tests cli/test_bed_cache.cpp ${PROJECT_SOURCE_DIR}/cli/bed_cache.cpp)
target_link_libraries(cli_tests PRIVATE pendular_catch_main pendular_engine pendular_safe_files Catch2::Catch2
  pendular_warnings)
catch_discover_tests(cli_tests PROPERTIES LABELS unit)

add_executable(render_tests render/test_render.cpp)
target_link_libraries(render_tests PRIVATE pendular_catch_main pendular_render pendular_experiments pendular_store Catch2::Catch2 pendular_warnings)
target_compile_definitions(render_tests PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(render_tests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" LABELS unit)

# The command-line program, driven as a user would.
add_test(NAME cli.capillary COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/capillary_cli.sh $<TARGET_FILE:pendular>)
add_test(NAME cli.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/resume_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME bad_input.catalogue COMMAND ${PROJECT_SOURCE_DIR}/tests/bad-input/run_catalogue.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
# The loaders under libFuzzer for 60 s (built with clang in build/fuzz by the script itself).
add_test(NAME fuzz.loaders COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} 60)
set_tests_properties(fuzz.loaders PROPERTIES TIMEOUT 900 LABELS fuzz)
add_test(NAME cli.faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.hostile COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.hostile_names COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile_names_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.readme COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.validate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
add_test(NAME validation.ci COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/validation_ci.sh $<TARGET_FILE:pendular>)
add_test(NAME cli.load COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/load_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
if(PENDULAR_MPI_FOUND)  # --mpi is built only with OpenMPI's development files
  add_test(NAME cli.mpi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_cli.sh $<TARGET_FILE:pendular> ${PROJECT_SOURCE_DIR})
endif()
add_test(NAME cli.reproduce COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/reproduce_cli.sh $<TARGET_FILE:pendular>)
# The house's dependencies run one way (scripts/check_layers.sh), and the check fails a planted back-edge.
# No C++ file reaches a shell (std::system, popen), and the check fails a planted call.
add_test(NAME house.no_shell COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_shell_cli.sh ${PROJECT_SOURCE_DIR})
add_test(NAME house.layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers_cli.sh ${PROJECT_SOURCE_DIR})
# Every C++ file as .clang-format makes it (clang-format-14), and the check fails a misindented copy.
add_test(NAME house.format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/format_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(house.layers house.format house.no_shell PROPERTIES LABELS unit)

# Benchmarks: built with the tests, run by hand (tests/bench/README.md); never pass/fail.
add_executable(render_bench bench/render_bench.cpp)
target_link_libraries(render_bench PRIVATE pendular_render fmt::fmt pendular_warnings)
set_target_properties(render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bench)
set_tests_properties(cli.capillary cli.run cli.resume cli.render bad_input.catalogue cli.faults cli.hostile cli.hostile_names cli.readme cli.load
                     cli.reproduce PROPERTIES LABELS cli)
set_tests_properties(validation.ci PROPERTIES LABELS "cli;validation")
if(PENDULAR_MPI_FOUND)
  set_tests_properties(cli.mpi PROPERTIES LABELS cli)
endif()
