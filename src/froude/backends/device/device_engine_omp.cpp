// The device backend on Thrust's OpenMP device system: the same source as the CUDA build, run on
// CPU threads (what CI tests here). THRUST_DEVICE_SYSTEM is set for this file by CMake.
#define FROUDE_DEVICE_NS omp
#include "froude/backends/device/device_engine_impl.hpp"
