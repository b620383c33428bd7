#pragma once
// The partitioned tests' shared part (tests/test_partitioned.cpp, tests/test_partitioned_levels.cpp):
// a gathered run compared with the whole-domain run, particle by particle, as numbers.
#include <cmath>
#include <cstddef>
#include <unordered_map>

#include <gtest/gtest.h>

#include <memory>

#include "froude/parallel/comm.hpp"
#include "froude/particles/particle_store.hpp"

namespace froude::test {

struct Mismatch {
  std::size_t count = 0, missing = 0;
  double worst_position = 0;
};

// Compares every particle of the gathered run with the whole-domain simulation by id.
inline Mismatch compare(const ParticleStore& whole, const ParticleStore& gathered) {
  Mismatch m;
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t i = 0; i < gathered.size(); ++i) at[gathered.id[i]] = i;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    const auto it = at.find(whole.id[i]);
    if (it == at.end()) { ++m.missing; continue; }
    const std::size_t j = it->second;
    const bool same = whole.x[i] == gathered.x[j] && whole.y[i] == gathered.y[j] && whole.z[i] == gathered.z[j] &&
                      whole.vx[i] == gathered.vx[j] && whole.vy[i] == gathered.vy[j] &&
                      whole.vz[i] == gathered.vz[j] && whole.rho[i] == gathered.rho[j];
    if (!same) {
      ++m.count;
      m.worst_position = std::max(m.worst_position, std::fabs(whole.x[i] - gathered.x[j]) +
                                                        std::fabs(whole.z[i] - gathered.z[j]));
    }
  }
  return m;
}

// A partitioned test program's main: the world made and handed to the tests through `world`,
// gtest's report from rank 0 only (every rank runs every test: they are collective), and one
// failing rank failing the run.
inline int run_tests_on_every_rank(int argc, char** argv, parallel::Comm*& world) {
  ::testing::InitGoogleTest(&argc, argv);
  std::unique_ptr<parallel::Comm> comm = parallel::make_world_comm();
  world = comm.get();
  if (comm->rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int rc = RUN_ALL_TESTS();
  return comm->max(double(rc)) > 0 ? 1 : 0;
}

} // namespace froude::test
