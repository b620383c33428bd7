// Picks the device engine: CUDA when it is built in and finds a GPU, else the OpenMP build.
#include "froude/backends/device/device_engine.hpp"

#include <stdexcept>

namespace froude::device {

namespace omp { std::unique_ptr<Engine> make_device_engine(const EngineStart& start, std::string name); }
#if defined(FROUDE_HAVE_CUDA)
namespace cuda {
std::unique_ptr<Engine> make_device_engine(const EngineStart& start, std::string name);
bool gpu_present(std::string* name);
} // namespace cuda
#endif

bool cuda_available(std::string* name) {
#if defined(FROUDE_HAVE_CUDA)
  return cuda::gpu_present(name);
#else
  (void)name;
  return false;
#endif
}

std::unique_ptr<Engine> make_engine(const EngineStart& start, DeviceSystem system) {
  std::string gpu;
  if (system != DeviceSystem::openmp && cuda_available(&gpu)) {
#if defined(FROUDE_HAVE_CUDA)
    return cuda::make_device_engine(start, gpu);
#endif
  }
  if (system == DeviceSystem::cuda)
    throw std::runtime_error("the device backend's CUDA build is not linked in or finds no GPU");
  return omp::make_device_engine(start, "openmp");
}

} // namespace froude::device
