find_package(benchmark REQUIRED)
add_executable(froude_microbench micro_benchmarks.cpp)
target_link_libraries(froude_microbench PRIVATE froude_core benchmark::benchmark froude_warnings)
target_compile_definitions(froude_microbench PRIVATE FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The device backend's check (bench/device-check.sh builds it on a GPU machine from
# bench/device-check/CMakeLists.txt; here it is built and smoke-run on the OpenMP build).
add_executable(froude_device_check device_check.cpp)
target_link_libraries(froude_device_check PRIVATE froude_core froude_warnings)
if(FROUDE_BUILD_TESTS)
  # Smoke runs (unit): the device check's own equivalence on a small dam break (exit 1 if a field
  # is off by more than 5e-4 of its scale), and `froude bench --backend device`.
  add_test(NAME device_check_smoke COMMAND froude_device_check --sizes 3e4 --tow-sizes 3e4 --check-size 2e4 --steps 3)
  set_tests_properties(device_check_smoke PROPERTIES LABELS unit PROCESSORS 2)
  add_test(NAME bench_device_smoke COMMAND froude bench ${PROJECT_SOURCE_DIR}/cases/bench/dambreak-2d-dsph.yaml --steps 5 --backend device)
  set_tests_properties(bench_device_smoke PROPERTIES LABELS unit PROCESSORS 2 PASS_REGULAR_EXPRESSION "backend +device on openmp")
endif()
