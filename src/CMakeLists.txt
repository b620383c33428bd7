add_library(froude_core
  froude/particles/particle_store.cpp
  froude/neighbours/cell_grid.cpp
  froude/backends/cpu/interactions.cpp
  froude/solver/simulation.cpp
  froude/solver/run_loop.cpp
  froude/setup/yaml_fields.cpp
  froude/setup/case_reader.cpp
  froude/setup/box_generator.cpp
  froude/setup/case_builder.cpp
  froude/gauges/gauges.cpp
  froude/io/atomic_file.cpp
  froude/io/vtp_writer.cpp
  froude/io/csv_series.cpp
  froude/io/summary_json.cpp
  froude/io/progress.cpp
)
target_include_directories(froude_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(froude_core
  PUBLIC OpenMP::OpenMP_CXX yaml-cpp fmt::fmt spdlog::spdlog
  PRIVATE froude_warnings)
