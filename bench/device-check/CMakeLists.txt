# A build of the device check from the engine's sources alone, for a GPU machine that has CUDA,
# CMake and g++ but none of froude's Debian packages (YAML, HDF5, DART, CGAL). Used by
# bench/device-check.sh; the normal build makes the same program as bench/froude_device_check.
cmake_minimum_required(VERSION 3.25)
set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION -std=c++20)
set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION -std=c++20)
if(NOT CMAKE_CUDA_ARCHITECTURES)
  set(CMAKE_CUDA_ARCHITECTURES 90)
endif()
project(froude_device_check LANGUAGES CXX CUDA)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CUDA_STANDARD 20)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CUDAToolkit REQUIRED)
set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
add_executable(froude_device_check
  ${CMAKE_CURRENT_SOURCE_DIR}/../device_check.cpp
  ${SRC}/froude/particles/particle_store.cpp
  ${SRC}/froude/neighbours/cell_grid.cpp
  ${SRC}/froude/backends/cpu/interactions.cpp
  ${SRC}/froude/backends/cpu/cpu_backend.cpp
  ${SRC}/froude/backends/cpu/cpu_backend_bodies.cpp
  ${SRC}/froude/backends/cpu/interactions_generic.cpp
  ${SRC}/froude/backends/cpu/interactions_avx2.cpp
  ${SRC}/froude/backends/cpu/interactions_avx512.cpp
  ${SRC}/froude/backends/device/device_engine.cpp
  ${SRC}/froude/backends/device/device_engine_omp.cpp
  ${SRC}/froude/backends/device/device_engine_cuda.cu)
target_include_directories(froude_device_check PRIVATE ${SRC})
target_compile_definitions(froude_device_check PRIVATE FROUDE_HAVE_CUDA)
target_compile_options(froude_device_check PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>
                       $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
target_link_libraries(froude_device_check PRIVATE OpenMP::OpenMP_CXX CUDA::cudart)
set(CCCL "")
foreach(_dir ${CUDAToolkit_INCLUDE_DIRS})
  list(APPEND CCCL ${_dir}/cccl)
endforeach()
set_source_files_properties(${SRC}/froude/backends/device/device_engine_omp.cpp PROPERTIES
  COMPILE_DEFINITIONS "THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_OMP" INCLUDE_DIRECTORIES "${CCCL}")
set_source_files_properties(${SRC}/froude/backends/cpu/interactions_generic.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
set_source_files_properties(${SRC}/froude/backends/cpu/interactions_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-fno-trapping-math")
set_source_files_properties(${SRC}/froude/backends/cpu/interactions_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma;-mprefer-vector-width=512;-fno-trapping-math")
