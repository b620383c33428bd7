#pragma once
// The device backend: every stage of the step resident in device memory (sort by cell, the pair
// pass, the dt reductions, the integrators' updates, periodic wrap, mirror reflection, the guard
// and the compaction of excluded particles, the floating bodies' load sums and motion, the open
// boundaries' buffers held). One source, written with Thrust and the FROUDE_HD
// pair and update functions of sph/, compiled twice: with nvcc for CUDA GPUs and with g++ on
// Thrust's OpenMP device system (the CPU build CI runs). This header shows no Thrust or CUDA type.
//
// The host keeps a copy only where it needs one: host_arrays() refreshes it (the store, the
// integrator's arrays, the guard's flags) for output, gauges, checkpoints, instability reports and
// the host-side features (mDBC, the open boundaries), which hand back what they wrote (take_host).
#include <memory>
#include <string>

#include "froude/backends/backend.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/particle_guard.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::device {

// The guard's flags (sph/particle_guard.hpp), as the CPU backend sets them.
using enum sph::GuardFlag;

// Whether a CUDA build is linked in and a GPU is present (its name in `name`).
bool cuda_available(std::string* name = nullptr);
// Which build runs: the CUDA one when a GPU is present, else the OpenMP one (automatic), or the
// one named (cuda without a GPU throws std::runtime_error).
enum class DeviceSystem { automatic, openmp, cuda };

// The device backend over a store as built or saved (walls first; they are sorted by cell here,
// the fluid at the first sort_fluid) and, for Verlet when resuming, the previous step. skin: the
// cell side less the kernel support (how far a particle may move between sorts).
std::unique_ptr<Backend> make_backend(const PhysicsParams& prm, const CellGrid& grid, double skin, ParticleStore store,
                                      VerletHistory previous = {}, DeviceSystem system = DeviceSystem::automatic);

// What the two builds of the engine start from (device_engine.cpp hands it over).
struct EngineStart {
  const PhysicsParams* prm = nullptr;
  const CellGrid* grid = nullptr;
  double skin = 0;
  ParticleStore* store = nullptr;       // walls sorted by cell; moved from
  CellRanges* wall_cells = nullptr;     // the walls' ranges; moved from
  VerletHistory* previous = nullptr;    // moved from
};

} // namespace froude::device
