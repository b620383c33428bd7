#pragma once
// The device backend: the whole time step resident in device memory (sort by cell, both pair
// passes, the dt reductions, both integrators, periodic wrap, mirror reflection, the guard and
// the compaction of excluded particles). One source, written with Thrust and the FROUDE_HD pair
// and update functions of sph/, compiled twice: with nvcc for CUDA GPUs and with g++ on Thrust's
// OpenMP device system (the CPU build CI runs). This header shows no Thrust or CUDA type.
//
// The host keeps the authoritative copy only where it needs one: `download` fills the host store
// (and the integrator's arrays) for output, gauges, checkpoints and instability reports.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/particle_guard.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::device {

// What a step did (the host advances its clock from it).
struct StepReport {
  enum class Outcome { ok, dt_below_min, flagged };
  Outcome outcome = Outcome::ok;
  double dt = 0;                 // the step taken (or, for dt_below_min, the one refused)
  bool clamped = false;          // dt raised to dtmin (guard: clamp)
  std::uint64_t pairs = 0;       // pair interactions evaluated (both passes)
  std::size_t excluded = 0;      // fluid particles dropped by the guard or for leaving the domain
};

// Where `download` writes: the host's copy of every array the step keeps.
struct HostState {
  ParticleStore* store = nullptr;
  CellRanges* fluid_cells = nullptr;
  std::vector<std::uint8_t>* exclude = nullptr;      // per fluid particle: the guard's flag
  std::vector<double>* x0 = nullptr; std::vector<double>* y0 = nullptr; std::vector<double>* z0 = nullptr;
  std::vector<float>* vx0 = nullptr; std::vector<float>* vy0 = nullptr; std::vector<float>* vz0 = nullptr;
  std::vector<float>* rho0 = nullptr;
  std::vector<float>* ax = nullptr; std::vector<float>* ay = nullptr; std::vector<float>* az = nullptr;
  std::vector<float>* drho = nullptr;
};

// The guard's flags (sph/particle_guard.hpp), as the CPU step sets them.
using enum sph::GuardFlag;

class Engine {
public:
  virtual ~Engine() = default;
  // The device: the GPU's name, or "openmp" for the CPU build.
  virtual std::string device_name() const = 0;
  // One step; `steps_done` counts the steps before it (Verlet's Euler cadence).
  virtual StepReport step(std::int64_t steps_done) = 0;
  virtual void download(const HostState& host) = 0;
  virtual std::size_t size() const = 0;
  virtual double bytes_per_particle() const = 0;
};

// What the engine starts from: the host store sorted by cell (walls, then fluid, as Simulation
// keeps it) and, for Verlet when resuming, the previous step's velocity and density.
struct EngineStart {
  const PhysicsParams* prm = nullptr;
  const CellGrid* grid = nullptr;
  double skin = 0;               // cell side minus kernel support: the predictor's resort test
  const ParticleStore* store = nullptr;
  const std::vector<float>* vx0 = nullptr; const std::vector<float>* vy0 = nullptr;
  const std::vector<float>* vz0 = nullptr; const std::vector<float>* rho0 = nullptr;
};

// Whether a CUDA build is linked in and a GPU is present (its name in `name`).
bool cuda_available(std::string* name = nullptr);
// Which build runs: the CUDA one when a GPU is present, else the OpenMP one (automatic), or the
// one named (cuda without a GPU throws std::runtime_error). What device_limit (device_limits.hpp)
// refuses is refused before this.
enum class DeviceSystem { automatic, openmp, cuda };
std::unique_ptr<Engine> make_engine(const EngineStart& start, DeviceSystem system = DeviceSystem::automatic);

} // namespace froude::device
