find_package(GTest REQUIRED)
include(GoogleTest)

add_library(froude_test_support STATIC test_support.cpp process.cpp)
target_link_libraries(froude_test_support PUBLIC froude_core GTest::gtest)
target_compile_definitions(froude_test_support PUBLIC FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Tests that run the solver on two threads: ctest -j2 must not run another beside them (OpenMP's
# spinning threads made an oversubscribed tow 30 times slower).
set(FROUDE_TWO_CORE_TESTS test_tow_chain test_device_backend test_device_levels test_partitioned_cli)

# Fast unit tests (label "unit") and physical validations (label "validation"); CI runs both.
# The sanitizer build runs only unit and integration tests (run-tests.sh --sanitize), so it does
# not build the validations (their compile time was 2-3 minutes of CI's sanitizer stage).
function(froude_test name label)
  if(FROUDE_SANITIZE AND label STREQUAL "validation")
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE froude_test_support GTest::gtest_main froude_warnings)
  target_compile_definitions(${name} PRIVATE FROUDE_BINARY="$<TARGET_FILE:froude>")
  # Validations run the solver on every core: tell ctest -j, so it does not oversubscribe them.
  set(procs 1)
  if(label STREQUAL "validation" OR name IN_LIST FROUDE_TWO_CORE_TESTS)
    set(procs 2)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} PROCESSORS ${procs} DISCOVERY_TIMEOUT 60)
endfunction()

# A test that runs the froude binary: built after it (where the test is built at all).
function(froude_test_runs_cli name)
  if(TARGET ${name})
    add_dependencies(${name} froude)
  endif()
endfunction()

froude_test(test_kernels unit test_kernels.cpp)
froude_test(test_mdbc unit test_mdbc.cpp)
froude_test(test_continued_flow unit test_continued_flow.cpp)
froude_test(test_footprint unit test_footprint.cpp)
froude_test(test_eos_and_pairs unit test_eos_and_pairs.cpp)
froude_test(test_interaction_paths unit test_interaction_paths.cpp)
froude_test(test_case_reader unit test_case_reader.cpp)
froude_test(test_periodic unit test_periodic.cpp)
froude_test(test_near_point unit test_near_point.cpp)
froude_test(test_corrected_interpolation unit test_corrected_interpolation.cpp)
froude_test(test_particle_fields unit test_particle_fields.cpp)
froude_test(test_device_backend unit test_device_backend.cpp)
froude_test(test_device_levels unit test_device_levels.cpp)
froude_test(test_backend_stages unit test_backend_stages.cpp)
froude_test(test_device_backend_3d validation test_device_backend_3d.cpp)
froude_test(test_symmetry unit test_symmetry.cpp)
froude_test(test_free_surface unit test_free_surface.cpp)
froude_test(test_savitsky unit test_savitsky.cpp)
add_dependencies(test_savitsky froude)
froude_test(test_bad_input unit test_bad_input.cpp)
froude_test(test_stl_mesh unit test_stl_mesh.cpp)
add_dependencies(test_stl_mesh froude)
froude_test(test_mesh_geometry unit test_mesh_geometry.cpp)
froude_test(test_conforming_layers unit test_conforming_layers.cpp)
froude_test(test_hydrostatics_and_hulls unit test_hydrostatics_and_hulls.cpp)
add_dependencies(test_hydrostatics_and_hulls froude)
froude_test(test_multibody unit test_multibody.cpp)
target_link_libraries(test_multibody PRIVATE Eigen3::Eigen)
froude_test(test_fuzz_regressions unit test_fuzz_regressions.cpp)
add_dependencies(test_fuzz_regressions froude)
add_dependencies(test_bad_input froude)
froude_test(test_still_water validation test_still_water.cpp)
froude_test(test_mdbc_validation validation test_mdbc_validation.cpp)
froude_test_runs_cli(test_mdbc_validation)
froude_test(test_dambreak_lobovsky validation test_dambreak_lobovsky.cpp)
froude_test(test_poiseuille validation test_poiseuille.cpp)
froude_test(test_open_boundaries validation test_open_boundaries.cpp)
froude_test(test_floating_bodies validation test_floating_bodies.cpp)
froude_test(test_symmetry_runs validation test_symmetry_runs.cpp)
froude_test_runs_cli(test_floating_bodies)

# The 2-D planing plate's reference (tools/planing_theory.py) against its closed-form limits.
add_test(NAME planing_theory_limits COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/planing_theory.py --check)
set_tests_properties(planing_theory_limits PROPERTIES LABELS unit)

# No include climbs from a lower layer to a higher one (docs/architecture.md "Layers"); --check
# first proves on a made-up tree that a climb is caught.
add_test(NAME include_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_layers.py --check
         ${PROJECT_SOURCE_DIR}/src/froude)
set_tests_properties(include_layers PROPERTIES LABELS unit)

# Smoke run of the benchmark harness: it must run and print its table; no timing check.
add_test(NAME bench_smoke COMMAND froude bench ${PROJECT_SOURCE_DIR}/cases/bench/dambreak-2d-dsph.yaml --steps 5)
set_tests_properties(bench_smoke PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "particle-steps/s")

# Partitioned runs: one executable run under mpirun on 1, 2 and 3 ranks (more ranks
# than cores: --oversubscribe; as root: --allow-run-as-root). One OpenMP thread per rank. Without
# MPI (the sanitizer build) it runs as one rank.
froude_test(test_slabs unit test_slabs.cpp)
add_executable(test_partitioned test_partitioned.cpp)
target_link_libraries(test_partitioned PRIVATE froude_test_support froude_warnings)
# Refinement levels cut into slabs: the same, on its own executable.
add_executable(test_partitioned_levels test_partitioned_levels.cpp)
target_link_libraries(test_partitioned_levels PRIVATE froude_test_support froude_warnings)
if(NOT FROUDE_HAVE_MPI)
  # The sanitizer build: the partitioned code on one rank, the short 2-D cases (3-D ones are slow there).
  add_test(NAME partitioned_one_rank COMMAND test_partitioned
           --gtest_filter=*Poiseuille*:*MirrorPlane*:*FloatingBoxAcross*:*MdbcHalo*-*DevicePeriodic*)
  set_tests_properties(partitioned_one_rank PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
  add_test(NAME partitioned_levels_one_rank COMMAND test_partitioned_levels --gtest_filter=*Channel*-*Device*)
  set_tests_properties(partitioned_levels_one_rank PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
endif()
if(FROUDE_HAVE_MPI)
  find_program(FROUDE_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  foreach(np 1 2 3)
    add_test(NAME partitioned_np${np}
             COMMAND ${FROUDE_MPIEXEC} -np ${np} --oversubscribe --allow-run-as-root --bind-to none
                     -x OMP_NUM_THREADS=1 $<TARGET_FILE:test_partitioned>)
    set_tests_properties(partitioned_np${np} PROPERTIES LABELS "unit;mpi" PROCESSORS 2)
    add_test(NAME partitioned_levels_np${np}
             COMMAND ${FROUDE_MPIEXEC} -np ${np} --oversubscribe --allow-run-as-root --bind-to none
                     -x OMP_NUM_THREADS=1 $<TARGET_FILE:test_partitioned_levels>)
    set_tests_properties(partitioned_levels_np${np} PROPERTIES LABELS "unit;mpi" PROCESSORS 2)
  endforeach()
  # The CLI under mpirun: gauges, snapshots, checkpoints and resume across rank counts.
  froude_test(test_partitioned_cli integration test_partitioned_cli.cpp)
  target_compile_definitions(test_partitioned_cli PRIVATE FROUDE_MPIEXEC="${FROUDE_MPIEXEC}")
  add_dependencies(test_partitioned_cli froude)
endif()

froude_test(test_tow unit test_tow.cpp)
# The tow chain on a tiny tow: runs the CLI.
froude_test(test_tow_chain integration test_tow_chain.cpp)
add_dependencies(test_tow_chain froude)
froude_test(test_tow_symmetry validation test_tow_symmetry.cpp)
froude_test_runs_cli(test_tow_symmetry)

# Checkpoint / resume, signals, instability guard, full disk: runs the CLI.
froude_test(test_long_runs integration test_long_runs.cpp)
add_dependencies(test_long_runs froude)
froude_test(test_refinement validation test_refinement.cpp)
froude_test(test_refinement_cli integration test_refinement_cli.cpp)
add_dependencies(test_refinement_cli froude)
