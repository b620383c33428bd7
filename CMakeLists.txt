cmake_minimum_required(VERSION 3.25)
project(froude VERSION 0.1.0 LANGUAGES C CXX)

# froude: weakly compressible SPH for free-surface flows. Dependencies are Debian packages only;
# nothing is fetched at configure or build time.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FROUDE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FROUDE_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(FROUDE_WERROR "Treat warnings as errors" OFF)
option(FROUDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# CGAL (header-only) checks meshes for self-intersections with exact predicates; only
# src/froude/geometry/mesh_validation.cpp includes it, to keep compile times short.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
# DART (libdart-dev) integrates the rigid bodies and reports joint reactions; only
# src/froude/bodies/dart_multibody.cpp includes it.
find_package(DART 6 REQUIRED CONFIG)

# The device backend (src/froude/backends/device/) is one Thrust source compiled twice: with g++ on
# Thrust's OpenMP device system (always, when Thrust's headers are found: CUDA's CCCL or Debian's
# libthrust-dev) and with nvcc for CUDA GPUs (when nvcc is found and FROUDE_CUDA is on).
# MPI: partitioned runs over many ranks (mpirun -np N froude run ...), on when MPI is found.
option(FROUDE_MPI "Build with MPI for partitioned runs when MPI is found" ON)
set(FROUDE_HAVE_MPI OFF)
if(FROUDE_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(FROUDE_HAVE_MPI ON)
  endif()
endif()
message(STATUS "froude: MPI ${FROUDE_HAVE_MPI}")

option(FROUDE_CUDA "Build the device backend for CUDA GPUs when nvcc is found" ON)
find_package(CUDAToolkit QUIET)
set(_froude_cccl "")
if(CUDAToolkit_FOUND)
  foreach(_dir ${CUDAToolkit_INCLUDE_DIRS})
    list(APPEND _froude_cccl ${_dir}/cccl)
  endforeach()
endif()
find_path(FROUDE_THRUST_INCLUDE_DIR thrust/version.h HINTS ${_froude_cccl} PATHS /usr/include)
if(NOT FROUDE_THRUST_INCLUDE_DIR)
  message(FATAL_ERROR "Thrust headers not found: install libthrust-dev (./setup.sh does) or the CUDA toolkit")
endif()
set(FROUDE_HAVE_CUDA OFF)
if(FROUDE_CUDA AND CUDAToolkit_FOUND AND CUDAToolkit_NVCC_EXECUTABLE)
  if(NOT CMAKE_CUDA_COMPILER)
    set(CMAKE_CUDA_COMPILER ${CUDAToolkit_NVCC_EXECUTABLE})
  endif()
  if(NOT CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 80 90) # A100 and H100 class; sm_75 is the least the code needs
  endif()
  # CMake 3.25 does not know nvcc 13's C++20 flag.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION -std=c++20)
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION -std=c++20)
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  set(FROUDE_HAVE_CUDA ON)
endif()
message(STATUS "froude device backend: OpenMP build (Thrust in ${FROUDE_THRUST_INCLUDE_DIR}), CUDA build ${FROUDE_HAVE_CUDA}")

add_library(froude_warnings INTERFACE)
target_compile_options(froude_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas)
if(FROUDE_WERROR)
  target_compile_options(froude_warnings INTERFACE -Werror)
endif()
if(FROUDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Under AddressSanitizer Eigen stops trusting glibc's malloc alignment and frees with its own
  # aligned allocator, while the (uninstrumented) DART library allocated with plain malloc: keep
  # the two in agreement. glibc's malloc is 16-byte aligned, all Eigen needs here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(FROUDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FROUDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
