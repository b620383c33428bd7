# CGAL's usage requirements include -frounding-math, which stops the neighbour loops from
# vectorising (2-D bench 3.0 -> 0.9 M particle-steps/s): the one file that includes CGAL is built
# on its own with them, and froude_core only links CGAL's libraries.
add_library(froude_cgal OBJECT froude/geometry/mesh_validation.cpp)
target_include_directories(froude_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(froude_cgal PRIVATE CGAL::CGAL fmt::fmt froude_warnings)

add_library(froude_core
  $<TARGET_OBJECTS:froude_cgal>
  froude/particles/particle_store.cpp
  froude/neighbours/cell_grid.cpp
  froude/backends/cpu/interactions.cpp
  froude/backends/cpu/interactions_generic.cpp
  froude/backends/cpu/interactions_avx2.cpp
  froude/backends/cpu/interactions_avx512.cpp
  froude/backends/cpu/cpu_backend.cpp
  froude/backends/cpu/cpu_backend_bodies.cpp
  froude/backends/device/device_engine.cpp
  froude/backends/device/device_engine_omp.cpp
  froude/solver/simulation.cpp
  froude/solver/floating_bodies.cpp
  froude/solver/body_output.cpp
  froude/solver/body_loads.cpp
  froude/parallel/slabs.cpp
  froude/parallel/particle_records.cpp
  froude/parallel/slab_link.cpp
  froude/parallel/partition.cpp
  froude/parallel/partitioned_simulation.cpp
  froude/run/run_loop.cpp
  froude/run/refined_run.cpp
  froude/run/refined_checkpoint.cpp
  froude/run/time_series.cpp
  froude/run/run_report.cpp
  froude/run/run_output.cpp
  froude/run/checkpoint.cpp
  froude/run/continued_flow.cpp
  froude/run/continued_start.cpp
  froude/run/partitioned_checkpoint.cpp
  froude/run/across_ranks.cpp
  froude/setup/yaml_fields.cpp
  froude/setup/case_reader.cpp
  froude/setup/mesh_item_reader.cpp
  froude/setup/body_reader.cpp
  froude/setup/body_builder.cpp
  froude/setup/particle_generator.cpp
  froude/setup/case_builder.cpp
  froude/setup/symmetry_check.cpp
  froude/levels/level_builder.cpp
  froude/levels/refined_simulation.cpp
  froude/levels/partitioned_levels.cpp
  froude/levels/refined_ranks.cpp
  froude/levels/refined_gauges.cpp
  froude/boundaries/fluid_sampling.cpp
  froude/boundaries/open_boundary.cpp
  froude/boundaries/corrected_interpolation.cpp
  froude/boundaries/mdbc.cpp
  froude/boundaries/moments_at_points.cpp
  froude/gauges/gauges.cpp
  froude/gauges/free_surface.cpp
  froude/towtank/savitsky.cpp
  froude/geometry/stl_mesh.cpp
  froude/geometry/mesh_transform.cpp
  froude/geometry/body_mass.cpp
  froude/geometry/mesh_solid.cpp
  froude/geometry/mesh_clip.cpp
  froude/geometry/surface_samples.cpp
  froude/geometry/mesh_particles.cpp
  froude/geometry/conforming_layers.cpp
  froude/geometry/body_frame.cpp
  froude/geometry/mesh_symmetry.cpp
  froude/bodies/dart_multibody.cpp
  froude/bodies/body_integrator.cpp
  froude/towtank/planing_hulls.cpp
  froude/towtank/hydrostatics.cpp
  froude/towtank/tow_reader.cpp
  froude/towtank/tow_hull.cpp
  froude/towtank/tank_case.cpp
  froude/towtank/tank_refinement.cpp
  froude/towtank/tow_statistics.cpp
  froude/towtank/tow_analysis.cpp
  froude/towtank/tow_surface.cpp
  froude/towtank/tow_equilibrium.cpp
  froude/towtank/tow_report.cpp
  froude/towtank/tow_pipeline.cpp
  froude/io/atomic_file.cpp
  froude/io/hdf5_archive.cpp
  froude/io/vtp_writer.cpp
  froude/io/vtp_reader.cpp
  froude/io/csv_series.cpp
  froude/io/summary_json.cpp
  froude/io/progress.cpp
)
target_include_directories(froude_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The tow plots' script is compiled in, so `froude tow` can write it beside any results.
file(READ ${PROJECT_SOURCE_DIR}/tools/plot_tow.py FROUDE_PLOT_TOW)
configure_file(froude/towtank/plot_script.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/froude/towtank/plot_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/plot_tow.py)
# No code reads errno from math functions; without this sqrt keeps a scalar error path that
# stops the neighbour loops from vectorising.
target_compile_options(froude_core PRIVATE -fno-math-errno)
target_compile_definitions(froude_core PRIVATE FROUDE_VERSION="${PROJECT_VERSION}")
target_link_libraries(froude_core
  PUBLIC OpenMP::OpenMP_CXX yaml-cpp fmt::fmt spdlog::spdlog
  PRIVATE froude_warnings HDF5::HDF5 $<LINK_ONLY:CGAL::CGAL> dart)
# The portable build stays portable: only these two files use wider instructions, and the
# dispatcher calls them only on processors that have them.
# -fno-trapping-math lets the vectoriser evaluate both sides of the pair terms' selects (no code
# traps floating-point exceptions; values are unchanged): without it, only AVX-512's masked
# instructions could if-convert the loops and the AVX2 and generic copies stayed scalar.
set_source_files_properties(froude/backends/cpu/interactions_generic.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
set_source_files_properties(froude/backends/cpu/interactions_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-fno-trapping-math")
set_source_files_properties(froude/backends/cpu/interactions_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma;-mprefer-vector-width=512;-fno-trapping-math")
# The device backend's OpenMP build: Thrust's OpenMP device system, for this file only.
set_source_files_properties(froude/backends/device/device_engine_omp.cpp PROPERTIES
  COMPILE_DEFINITIONS "THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_OMP"
  COMPILE_OPTIONS "-isystem;${FROUDE_THRUST_INCLUDE_DIR}") # a system directory: its warnings are not ours
if(FROUDE_SANITIZE)
  # Thrust reads a device_reference through a null execution-policy pointer it never dereferences
  # (thrust/detail/reference.h): UBSan's null check flags that idiom in Thrust's own headers, so
  # this one check is off for this file (AddressSanitizer and the other UB checks stay on).
  set_property(SOURCE froude/backends/device/device_engine_omp.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-sanitize=null")
endif()
if(FROUDE_HAVE_MPI)
  target_sources(froude_core PRIVATE froude/parallel/mpi_comm.cpp)
  target_link_libraries(froude_core PRIVATE MPI::MPI_CXX)
else()
  target_sources(froude_core PRIVATE froude/parallel/no_mpi_comm.cpp)
endif()
if(FROUDE_HAVE_CUDA)
  add_library(froude_device_cuda OBJECT froude/backends/device/device_engine_cuda.cu)
  target_include_directories(froude_device_cuda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(froude_device_cuda PRIVATE --expt-relaxed-constexpr)
  # CI compiles the CUDA source too (nvcc is there without a GPU), with warnings as errors: nvcc's
  # own and the host compiler's (its OpenMP pragmas are ignored there, as in the other builds).
  if(FROUDE_WERROR)
    target_compile_options(froude_device_cuda PRIVATE "SHELL:--Werror all-warnings" "SHELL:-Xcompiler -Wall,-Wextra,-Wno-unknown-pragmas,-Werror")
  endif()
  target_link_libraries(froude_device_cuda PRIVATE CUDA::cudart)
  target_sources(froude_core PRIVATE $<TARGET_OBJECTS:froude_device_cuda>)
  target_link_libraries(froude_core PRIVATE CUDA::cudart)
  set_source_files_properties(froude/backends/device/device_engine.cpp PROPERTIES COMPILE_DEFINITIONS FROUDE_HAVE_CUDA)
endif()
