// Picks the device engine: CUDA when it is built in and finds a GPU, else the OpenMP build.
#include "froude/backends/device/device_engine.hpp"

#include <stdexcept>
#include <vector>

namespace froude::device {

namespace omp { std::unique_ptr<Backend> make_device_engine(const EngineStart& start, std::string name); }
#if defined(FROUDE_HAVE_CUDA)
namespace cuda {
std::unique_ptr<Backend> make_device_engine(const EngineStart& start, std::string name);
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

std::unique_ptr<Backend> make_backend(const PhysicsParams& prm, const CellGrid& grid, double skin, ParticleStore store,
                                      VerletHistory previous, DeviceSystem system) {
  // The walls sorted by cell once here, on the host, with Verlet's previous step following them
  // (with floating bodies the engine re-sorts them after every step: sort_walls).
  CellSorter walls;
  CellRanges wall_cells;
  std::vector<double> scratch;
  previous.check(store.size());
  const std::size_t nb = store.boundary_count();
  walls.sort(grid, store.x.data(), store.y.data(), store.z.data(), nb, nullptr, wall_cells, store.id.data());
  store.permute(0, walls.permutation(), scratch);
  if (!previous.vx.empty())
    for (auto* v : {&previous.vx, &previous.vy, &previous.vz, &previous.rho})
      gather_range(*v, 0, walls.permutation(), scratch);
  const EngineStart start{&prm, &grid, skin, &store, &wall_cells, &previous};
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
