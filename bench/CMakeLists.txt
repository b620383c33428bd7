find_package(benchmark REQUIRED)
add_executable(froude_microbench micro_benchmarks.cpp)
target_link_libraries(froude_microbench PRIVATE froude_core benchmark::benchmark froude_warnings)
target_compile_definitions(froude_microbench PRIVATE FROUDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
