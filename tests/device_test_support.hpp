#pragma once
// The device-backend tests' shared part: a case stepped by both backends and compared particle by
// particle (tests/test_device_backend.cpp, unit; tests/test_device_backend_3d.cpp, validation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/solver/simulation.hpp"

namespace froude::test {

inline Simulation make(const BuiltCase& b, BackendKind backend) {
  PhysicsParams prm = b.physics;
  prm.backend = backend;
  return Simulation(prm, b.particles, b.domain, b.open_boundaries, b.bodies.bodies.empty() ? nullptr : &b.bodies);
}

struct Difference {
  double position = 0, velocity = 0, density = 0; // largest difference over scale
  double body = 0;                                 // floating bodies: largest CoG difference over dp
  MdbcCounts cpu_mdbc, device_mdbc;                // mDBC: what the ghosts found in the last pass
  double time = 0;                                 // relative
  std::size_t cpu_n = 0, device_n = 0;
  std::uint64_t cpu_pairs = 0, device_pairs = 0;
};

// The largest particle differences between two states of a case of physics prm (the reference
// first), by id; the counts too.
inline void particle_difference(const PhysicsParams& prm, const ParticleStore& a, const ParticleStore& d,
                                Difference& r) {
  r.cpu_n = a.size();
  r.device_n = d.size();
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t i = 0; i < d.size(); ++i) at[d.id[i]] = i;
  double vmax = 0, drho = 0;
  const double rho0 = prm.eos.rho0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    vmax = std::max(vmax, std::sqrt(double(a.vx[i]) * a.vx[i] + double(a.vy[i]) * a.vy[i] + double(a.vz[i]) * a.vz[i]));
    drho = std::max(drho, std::fabs(double(a.rho[i]) - rho0));
  }
  drho = std::max(drho, 1e-3 * rho0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end()) {
      ADD_FAILURE() << "particle " << a.id[i] << " missing";
      continue;
    }
    const std::size_t j = it->second;
    const double dx = std::hypot(a.x[i] - d.x[j], a.y[i] - d.y[j], a.z[i] - d.z[j]);
    const double dv = std::hypot(double(a.vx[i] - d.vx[j]), double(a.vy[i] - d.vy[j]), double(a.vz[i] - d.vz[j]));
    r.position = std::max(r.position, dx / prm.dp);
    r.velocity = std::max(r.velocity, dv / vmax);
    r.density = std::max(r.density, std::fabs(double(a.rho[i]) - double(d.rho[j])) / drho);
  }
}

// The largest floating-body CoG difference over dp between two runs.
inline double body_difference(const PhysicsParams& prm, const FloatingBodies* a, const FloatingBodies* d) {
  double worst = 0;
  for (std::size_t k = 0; a && k < a->size(); ++k) {
    const bodies::BodyState bc = a->state(k), bd = d->state(k);
    worst = std::max(worst, std::hypot(bc.x[0] - bd.x[0], bc.x[1] - bd.x[1], bc.x[2] - bd.x[2]) / prm.dp);
  }
  return worst;
}

// The largest differences between two runs of one case (the CPU backend's first), particle by id.
inline Difference difference(const Simulation& cpu, const Simulation& dev) {
  Difference r;
  r.cpu_pairs = cpu.interactions();
  r.device_pairs = dev.interactions();
  r.time = std::fabs(dev.time() - cpu.time()) / cpu.time();
  r.cpu_mdbc = cpu.mdbc_counts();
  r.device_mdbc = dev.mdbc_counts();
  r.body = body_difference(cpu.params(), cpu.bodies(), dev.bodies());
  particle_difference(cpu.params(), cpu.particles(), dev.particles(), r);
  return r;
}

inline Difference compare(const BuiltCase& b, int steps) {
  Simulation cpu = make(b, BackendKind::cpu), dev = make(b, BackendKind::device);
  EXPECT_STREQ(dev.backend_name(), "device");
  for (int s = 0; s < steps; ++s) {
    cpu.step();
    dev.step();
    if (cpu.instability() || dev.instability()) {
      ADD_FAILURE() << "went unstable at step " << s;
      return {};
    }
  }
  // Open boundaries: the same particles released, converted, removed and numbered on both.
  const OpenBoundaryCounters c = cpu.clock().open_boundaries, d = dev.clock().open_boundaries;
  EXPECT_EQ(c.particles_in, d.particles_in);
  EXPECT_EQ(c.particles_out, d.particles_out);
  EXPECT_EQ(c.removed, d.removed);
  EXPECT_EQ(c.next_id, d.next_id);
  return difference(cpu, dev);
}

// The tolerances of expect_equivalent, as fractions of each field's scale (see the top of
// test_device_backend.cpp); a test that loosens one says why.
struct Tolerance {
  double position = 5e-4, velocity = 5e-4, density = 5e-4, time = 5e-4;
};

// The particle counts, fields, time and bodies within the tolerances; the pair counts within 1 %
// (lattice pairs exactly at the support radius go in or out by one rounding, see
// test_interaction_paths.cpp).
inline void expect_fields_within(const Difference& r, const Tolerance& tol) {
  EXPECT_EQ(r.cpu_n, r.device_n);
  EXPECT_LT(r.position, tol.position);
  EXPECT_LT(r.velocity, tol.velocity);
  EXPECT_LT(r.density, tol.density);
  EXPECT_LT(r.time, tol.time);
  EXPECT_LT(r.body, tol.position);
  EXPECT_NEAR(double(r.device_pairs) / double(r.cpu_pairs), 1.0, 0.01);
}

inline void expect_within(const std::string& what, const Difference& r, const Tolerance& tol) {
  std::printf("%-40s n %zu: position %.2e dp, velocity %.2e, density %.2e, time %.1e, body %.1e dp, pairs %+.4f %%\n",
              what.c_str(), r.cpu_n, r.position, r.velocity, r.density, r.time, r.body,
              100.0 * (double(r.device_pairs) / double(r.cpu_pairs) - 1.0));
  expect_fields_within(r, tol);
  // mDBC: the same ghosts first order, Shepard and dry (a ghost at a threshold may go either way by
  // one rounding: within 1 % of the walls).
  const MdbcCounts& c = r.cpu_mdbc;
  const MdbcCounts& d = r.device_mdbc;
  const double walls = double(c.first_order + c.shepard + c.dry);
  EXPECT_NEAR(double(d.first_order), double(c.first_order), 0.01 * walls);
  EXPECT_NEAR(double(d.shepard), double(c.shepard), 0.01 * walls);
  EXPECT_NEAR(double(d.dry), double(c.dry), 0.01 * walls);
  EXPECT_NEAR(double(d.dry_in_fluid), double(c.dry_in_fluid), 0.01 * walls);
  if (walls > 0)
    std::printf("%-40s mDBC ghosts: first order %llu / %llu, Shepard %llu / %llu, dry %llu / %llu (cpu / device)\n",
                "", (unsigned long long)c.first_order, (unsigned long long)d.first_order, (unsigned long long)c.shepard,
                (unsigned long long)d.shepard, (unsigned long long)c.dry, (unsigned long long)d.dry);
}

inline void expect_equivalent(const std::string& what, const BuiltCase& b, int steps = 100, Tolerance tol = {}) {
  SCOPED_TRACE(what);
  expect_within(what, compare(b, steps), tol);
}

inline BuiltCase from_file(const std::string& rel, const std::vector<std::string>& overrides = {}) {
  return build_case(read_case(std::string(FROUDE_SOURCE_DIR) + "/" + rel, overrides));
}

inline BuiltCase from_text(const std::string& yaml) { return build_case(parse_case(yaml, "inline.yaml", {})); }


} // namespace froude::test
