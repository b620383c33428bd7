// The device backend compiled by nvcc for CUDA GPUs (optional in CMake: built when nvcc is found).
#include <cuda_runtime.h>

#define FROUDE_DEVICE_NS cuda
#include "froude/backends/device/device_engine_impl.hpp"

namespace froude::device::cuda {

// The first GPU, if the runtime finds one (no driver, or no device: false).
bool gpu_present(std::string* name) {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count < 1) {
    cudaGetLastError(); // clear the sticky error of a machine without a driver
    return false;
  }
  cudaDeviceProp prop{};
  if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return false;
  if (name) *name = prop.name;
  return true;
}

} // namespace froude::device::cuda
