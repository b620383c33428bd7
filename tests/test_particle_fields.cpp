// The store's one list of per-particle arrays (for_each_field): it names every array of the store,
// and the loops that walk it (permute, truncate, the length checks, the whole-particle records
// sent between ranks) carry every array it names.
#include <gtest/gtest.h>

#include <stdexcept>
#include <set>
#include <string>

#include "froude/parallel/particle_records.hpp"
#include "froude/particles/particle_store.hpp"

namespace froude {
namespace {

// Three walls (surfaces; walls 1 and 2 on body 0) and five fluid particles, every value of every
// array a different function of the particle's id, and ghost marks.
ParticleStore all_fields_store() {
  std::vector<ParticleRecord> walls(3), fluid(5);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    ParticleRecord& r = walls[k];
    r.kind = ParticleKind::fixed_wall;
    r.wall_normal[2] = 1.f;
    r.wall_dist = 0.1f * float(k);
    r.body = k == 0 ? -1 : 0;
  }
  ParticleStore s(walls, fluid, true);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v = double(s.id[i]);
    s.x[i] = v + 0.1; s.y[i] = v + 0.2; s.z[i] = v + 0.3;
    s.vx[i] = float(v) + 1.f; s.vy[i] = float(v) + 2.f; s.vz[i] = float(v) + 3.f; s.rho[i] = 1000.f + float(v);
    s.ghost.push_back(std::uint8_t(i % 2));
  }
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    s.wall_nx[i] = float(i) + 0.5f;
    s.body_lx[i] = double(i) - 1.0; s.body_ly[i] = double(i) - 2.0; s.body_lz[i] = double(i) - 3.0;
  }
  return s;
}

// Every value of every array of s, particle by particle, as text: stores compare equal field by field.
std::vector<std::string> values_of(const ParticleStore& s, std::size_t i) {
  std::vector<std::string> out;
  for_each_field(s, [&](const FieldInfo& f, const auto& v) {
    if (i < v.size()) out.push_back(std::string(f.name) + "=" + std::to_string(double(v[i])));
  });
  return out;
}

TEST(ParticleFields, TheListNamesEveryArrayOfTheStoreOnce) {
  ParticleStore s;
  std::set<std::string> names;
  std::size_t count = 0;
  for_each_field(s, [&](const FieldInfo& f, const auto&) {
    names.insert(f.name);
    ++count;
  });
  EXPECT_EQ(names.size(), count); // no name twice
  // Every data member of the store but the boundary count is a std::vector: an array added to the
  // store and not to the list changes its size and fails here.
  EXPECT_EQ(sizeof(ParticleStore), count * sizeof(std::vector<double>) + sizeof(std::size_t));
}

TEST(ParticleFields, PermuteAndTruncateMoveEveryArray) {
  ParticleStore s = all_fields_store();
  const ParticleStore before = s;
  std::vector<double> scratch;
  // Reverse the fluid, then the walls.
  const std::vector<std::uint32_t> fluid_perm = {4, 3, 2, 1, 0}, wall_perm = {2, 1, 0};
  s.permute(s.fluid_begin(), fluid_perm, scratch);
  s.permute(0, wall_perm, scratch);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t was = i < 3 ? 2 - i : 3 + (4 - (i - 3));
    EXPECT_EQ(values_of(s, i), values_of(before, was)) << "slot " << i;
  }
  s.truncate_fluid(2);
  for_each_field(s, [&](const FieldInfo& f, const auto& v) {
    EXPECT_EQ(v.size(), walls_only(f.set) ? 3u : 6u) << f.name;
  });
}

TEST(ParticleFields, LengthCheckNamesTheArrayThatDisagrees) {
  ParticleStore s = all_fields_store();
  s.wall_dist.push_back(0.f);
  try {
    s.set_boundary_count(3);
    FAIL() << "a wall array one too long was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'wall_dist' holds 4 values where 3 were expected"), std::string::npos)
        << e.what();
  }
}

TEST(ParticleFields, WholeParticleRecordsCarryEveryArray) {
  const ParticleStore s = all_fields_store();
  VerletHistory h;
  for (std::size_t i = 0; i < s.size(); ++i) {
    h.vx.push_back(float(i)); h.vy.push_back(2.f * float(i)); h.vz.push_back(3.f * float(i)); h.rho.push_back(999.f);
  }
  // Sent in reverse order: the assembler puts walls first and each set in id order.
  parallel::Bytes b;
  for (std::size_t k = s.size(); k-- > 0;) parallel::StoreAssembler::put(b, s, h, k, s.ghost[k] != 0);
  parallel::StoreAssembler a(true, true, true);
  a.take(b);
  const parallel::ParticleSet out = a.assemble();
  ASSERT_EQ(out.store.size(), s.size());
  ASSERT_EQ(out.store.boundary_count(), s.boundary_count());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(values_of(out.store, i), values_of(s, i)) << "particle " << i;
  EXPECT_EQ(out.history.vy, h.vy);
  EXPECT_EQ(out.history.rho, h.rho);
}

} // namespace
} // namespace froude
