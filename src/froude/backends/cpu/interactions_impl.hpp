// The interaction loops, compiled once per instruction set (generic, AVX2, AVX-512) by the
// interactions_*.cpp files, each defining FROUDE_ISA_NS; interactions.cpp picks one at run time.
// The inner loops run over contiguous cell rows and are written branch-free so that
// `omp simd` vectorises them.
#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "froude/backends/cpu/interactions.hpp"
#include "froude/sph/eos.hpp"
#include "froude/sph/fluid_pair.hpp"
#include "froude/sph/pair_constants.hpp"
#include "froude/sph/pair_terms.hpp"

namespace froude::cpu::FROUDE_ISA_NS {
namespace {

// The constants of the pair terms (shared with the device backend).
using Constants = sph::PairConstants;
inline Constants make_constants(const PhysicsParams& prm) { return sph::make_pair_constants(prm); }

// The neighbours of one cell (its 3 x 3 or 3 x 3 x 3 block) copied into contiguous arrays with
// positions relative to the cell corner in float. Every particle of the cell then runs a full-width
// SIMD loop over the same block: the copy is shared by all of them and no loop has a ragged tail
// (the block is padded with inert far-away entries to a multiple of kPad).
constexpr std::size_t kPad = 16;

struct Block {
  // Position relative to the cell corner, velocity, density, its reciprocal and the pressure
  // (both formed here, once per block entry, rather than once per pair).
  std::vector<float> x, y, z, vx, vy, vz, rho, ir, p;
  std::vector<float> nx, ny, nz, d; // wall blocks with the Morris no-slip: wall normal and depth
  std::size_t n = 0;

  void clear() { n = 0; }
  void reserve(std::size_t m) {
    if (x.size() >= m) return;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &rho, &ir, &p, &nx, &ny, &nz, &d}) v->resize(m);
  }
  // Pads with inert far-away entries (r^2 ~ 1e12: outside any support) to a multiple of kPad.
  void pad(float rho0, bool surfaces) {
    const std::size_t m = (n + kPad - 1) / kPad * kPad;
    reserve(m);
    for (std::size_t j = n; j < m; ++j) {
      x[j] = y[j] = z[j] = 1e6f;
      vx[j] = vy[j] = vz[j] = p[j] = 0.f;
      rho[j] = rho0;
      ir[j] = 1.f / rho0;
      if (surfaces) nx[j] = ny[j] = nz[j] = d[j] = 0.f; // finite, inert
    }
    n = m;
  }
};

template <int Dim>
void fill_block(Block& blk, const CellGrid& g, const int ic[3], const CellRanges& ranges, std::size_t base,
                const ParticleView& p, const sph::TaitEos& eos, const double o[3],
                const WallSurfaceView* surf = nullptr) {
  blk.clear();
  for_each_neighbour_row(g, ic[0], ic[1], ic[2], ranges.begin.data(), base,
                         [&](std::size_t b0, std::size_t b1, const CellImage& im) {
    const std::size_t j0 = blk.n, m = b1 - b0;
    blk.reserve(j0 + m + kPad);
    // Mirror images: every vector (position, velocity, wall normal) reflected, scalars as they are.
    const float sx = im.sign[0], sy = im.sign[1], sz = im.sign[2];
    if (surf) { // the wall normals and depths, for the wall models
      for (std::size_t k = 0; k < m; ++k) {
        blk.nx[j0 + k] = sx * surf->nx[b0 + k]; blk.ny[j0 + k] = Dim == 3 ? sy * surf->ny[b0 + k] : 0.f;
        blk.nz[j0 + k] = sz * surf->nz[b0 + k]; blk.d[j0 + k] = surf->dist[b0 + k];
      }
    }
    float* __restrict bx = blk.x.data() + j0; float* __restrict by = blk.y.data() + j0;
    float* __restrict bz = blk.z.data() + j0; float* __restrict bvx = blk.vx.data() + j0;
    float* __restrict bvy = blk.vy.data() + j0; float* __restrict bvz = blk.vz.data() + j0;
    float* __restrict brho = blk.rho.data() + j0; float* __restrict bir = blk.ir.data() + j0;
    float* __restrict bp = blk.p.data() + j0;
    const sph::TaitEos e = eos;
    if (!im.mirrored) {
      // The origin moved by the periodic shift: one subtraction per particle, as without.
      const double ox = o[0] - im.shift[0], oy = o[1] - im.shift[1], oz = o[2] - im.shift[2];
#pragma omp simd
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t b = b0 + k;
        bx[k] = float(p.x[b] - ox); by[k] = Dim == 3 ? float(p.y[b] - oy) : 0.f; bz[k] = float(p.z[b] - oz);
        bvx[k] = p.vx[b]; bvy[k] = Dim == 3 ? p.vy[b] : 0.f; bvz[k] = p.vz[b];
        const float r = p.rho[b];
        brho[k] = r; bir[k] = 1.f / r;
      }
    } else {
      const double ox = im.shift[0] - o[0], oy = im.shift[1] - o[1], oz = im.shift[2] - o[2];
      const double dsx = sx, dsy = sy, dsz = sz;
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t b = b0 + k;
        bx[k] = float(dsx * p.x[b] + ox); by[k] = Dim == 3 ? float(dsy * p.y[b] + oy) : 0.f;
        bz[k] = float(dsz * p.z[b] + oz);
        if (im.is_itself(p.x[b], Dim == 3 ? p.y[b] : 0.0, p.z[b])) bx[k] = by[k] = bz[k] = 1e6f; // inert
        bvx[k] = sx * p.vx[b]; bvy[k] = Dim == 3 ? sy * p.vy[b] : 0.f; bvz[k] = sz * p.vz[b];
        const float r = p.rho[b];
        brho[k] = r; bir[k] = 1.f / r;
      }
    }
    if (e.gamma == 7.f) {
#pragma omp simd
      for (std::size_t k = 0; k < m; ++k) bp[k] = e.pressure_gamma7(brho[k]);
    } else {
      for (std::size_t k = 0; k < m; ++k) bp[k] = e.pressure(brho[k]);
    }
    blk.n = j0 + m;
  });
  blk.pad(eos.rho0, surf != nullptr);
}

// The geometry of one block lane, shared by the fluid and wall loops: relative position, squared
// distance and the kernel gradient factor (0 outside the support or for the particle itself).
// Branch-free and always inlined, so the SIMD loops around it still vectorise.
struct LaneGeometry {
  float dx, dy, dz, r2, fw;
  bool in;
};
template <int Dim, class Kernel>
[[gnu::always_inline]] inline LaneGeometry lane_geometry(const Kernel& kl, float xa, float ya, float za,
                                                        float bxj, float byj, float bzj, float r2max) {
  LaneGeometry g;
  g.dx = xa - bxj;
  g.dy = Dim == 3 ? ya - byj : 0.f;
  g.dz = za - bzj;
  g.r2 = g.dx * g.dx + g.dy * g.dy + g.dz * g.dz;
  g.in = (g.r2 < r2max) & (g.r2 > 1e-18f); // no short-circuit: no branch
  const float fw_any = kl.grad_factor(std::sqrt(g.r2)); // every lane computes, then selects
  g.fw = g.in ? fw_any : 0.f;
  return g;
}

// The chunks of a block (kPad consecutive entries) with at least one entry within the support of
// a target: the others would add exact zeros. A chunk's entries are consecutive particles of one
// or two cells, close together, so in 3-D about 58 % of the chunks (2-D 33 %) lie wholly beyond
// the support of a given particle. The list is built without branches (a `continue` per chunk
// mispredicted and cost more than it saved), and the test of a chunk is a vector compare whose
// mask is read directly: written as an `omp simd reduction` it became a horizontal OR tree that
// cost as much as the chunks it skipped on AVX-512. The 128-bit form serves the AVX2 copy too (as
// fast there as a 256-bit one, measured). The threshold is widened by 1e-5 so that no chunk with
// a lane inside the support is ever skipped, whatever the rounding.
struct ChunkList {
  std::vector<std::uint32_t> j0; // first entry of each chunk in reach
  std::size_t m = 0;
};

template <int Dim>
[[gnu::always_inline]] inline bool chunk_in_reach(const float* __restrict bx, const float* __restrict by,
                                                  const float* __restrict bz, float xa, float ya, float za,
                                                  float r2reach) {
  static_assert(kPad == 16, "the vector paths below test 16 lanes");
#if defined(__AVX512F__)
  const __m512 dx = _mm512_sub_ps(_mm512_set1_ps(xa), _mm512_loadu_ps(bx));
  const __m512 dz = _mm512_sub_ps(_mm512_set1_ps(za), _mm512_loadu_ps(bz));
  __m512 r2 = _mm512_fmadd_ps(dz, dz, _mm512_mul_ps(dx, dx));
  if constexpr (Dim == 3) {
    const __m512 dy = _mm512_sub_ps(_mm512_set1_ps(ya), _mm512_loadu_ps(by));
    r2 = _mm512_fmadd_ps(dy, dy, r2);
  }
  return _mm512_cmp_ps_mask(r2, _mm512_set1_ps(r2reach), _CMP_LT_OQ) != 0;
#elif defined(__SSE2__)
  __m128 hit = _mm_setzero_ps();
  for (int h = 0; h < 16; h += 4) {
    const __m128 dx = _mm_sub_ps(_mm_set1_ps(xa), _mm_loadu_ps(bx + h));
    const __m128 dz = _mm_sub_ps(_mm_set1_ps(za), _mm_loadu_ps(bz + h));
    __m128 r2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dz, dz));
    if constexpr (Dim == 3) {
      const __m128 dy = _mm_sub_ps(_mm_set1_ps(ya), _mm_loadu_ps(by + h));
      r2 = _mm_add_ps(r2, _mm_mul_ps(dy, dy));
    }
    hit = _mm_or_ps(hit, _mm_cmplt_ps(r2, _mm_set1_ps(r2reach)));
  }
  return _mm_movemask_ps(hit) != 0;
#else
  unsigned any = 0;
#pragma omp simd reduction(| : any)
  for (std::size_t l = 0; l < kPad; ++l) {
    const float dx = xa - bx[l], dy = Dim == 3 ? ya - by[l] : 0.f, dz = za - bz[l];
    any |= dx * dx + dy * dy + dz * dz < r2reach ? 1u : 0u;
  }
  return any != 0;
#endif
}

template <int Dim>
[[gnu::always_inline]] inline void chunks_in_reach(const Block& blk, float xa, float ya, float za, float r2max,
                                                   ChunkList& out) {
  const std::size_t n = blk.n;
  if (out.j0.size() < n / kPad) out.j0.resize(n / kPad);
  const float r2reach = r2max * (1.f + 1e-5f);
  std::uint32_t* __restrict list = out.j0.data();
  std::size_t m = 0;
  for (std::size_t j0 = 0; j0 < n; j0 += kPad) {
    list[m] = std::uint32_t(j0);
    m += chunk_in_reach<Dim>(blk.x.data() + j0, blk.y.data() + j0, blk.z.data() + j0, xa, ya, za, r2reach) ? 1 : 0;
  }
  out.m = m;
}

// Runs body(l, j) for every lane of every chunk of `blk` within reach of target t: lane l of the
// lane sums, block entry j. The one loop both block loops share; `omp simd` sits here, and the
// bodies are always-inlined lambdas so the loop still vectorises. Returns the lanes evaluated.
template <int Dim, class LaneBody>
[[gnu::always_inline]] inline std::size_t for_lanes_in_reach(const Block& blk, float xa, float ya, float za,
                                                             float r2max, ChunkList& reach, LaneBody&& body) {
  chunks_in_reach<Dim>(blk, xa, ya, za, r2max, reach);
  const std::uint32_t* __restrict chunk = reach.j0.data();
  const std::size_t m = reach.m;
  // Chunks of exactly kPad lanes: a constant trip count that the compiler maps onto whole vectors.
  for (std::size_t c = 0; c < m; ++c) {
    const std::size_t j0 = chunk[c];
#pragma omp simd
    for (std::size_t l = 0; l < kPad; ++l) body(l, j0 + l);
  }
  return m * kPad;
}

struct Sums {
  float ax = 0.f, ay = 0.f, az = 0.f, ar = 0.f, visc = 0.f;
  std::uint64_t pairs = 0;
  std::uint64_t lanes = 0; // block entries evaluated, padding included
};

// Per-lane partial sums over a block: lane l accumulates entries l, l + kPad, l + 2 kPad, ... and
// the lanes are folded once per block. An `omp simd reduction` inside the chunk loop would fold
// all kPad lanes after every chunk, one scalar add at a time (GCC 12 keeps the order): in 3-D that
// was most of the loop's time. The fixed lane order also makes the sums the same on every ISA.
struct LaneSums {
  alignas(64) float ax[kPad] = {}, ay[kPad] = {}, az[kPad] = {}, ar[kPad] = {}, visc[kPad] = {};
  alignas(64) unsigned cnt[kPad] = {};

  void fold_into(Sums& s, std::size_t lanes) const {
    float sx = 0.f, sy = 0.f, sz = 0.f, sr = 0.f, sv = 0.f;
    unsigned c = 0;
    for (std::size_t l = 0; l < kPad; ++l) {
      sx += ax[l]; sy += ay[l]; sz += az[l]; sr += ar[l];
      sv = std::max(sv, visc[l]);
      c += cnt[l];
    }
    s.ax += sx; s.ay += sy; s.az += sz; s.ar += sr;
    s.visc = std::max(s.visc, sv);
    s.pairs += c;
    s.lanes += lanes;
  }
};

// Contributions of a block of neighbours to fluid particle a (position relative to the same
// corner), each lane's from sph::fluid_pair_terms (the one composition of the pair terms). FromWall selects the wall mass and viscosity factor and drops density diffusion
// unless diffusion_with_walls is set. NoSlip (walls only) scales the laminar term's velocity
// difference by Morris et al.'s (1997) beta = 1 + min(4, d_b / d_a): the wall velocity
// extrapolated behind the surface (d: distances to the wall surface, from the block's normal and
// depth). Morris capped beta at 1.5; with several wall layers the ratio reaches 7 for the first
// fluid row and that cap leaves 4 % slip error in Poiseuille flow at 40 particles across, the cap
// of 5 used here 1.7 % (docs/validation.md). NormalOnly (walls only) feeds the viscous terms the
// wall-normal part of the relative velocity: a free-slip wall whose normal oscillations are still
// damped (without any viscosity a current sliding over DBC walls goes unstable).
// The target particle of the loops below: position relative to the block's corner, velocity,
// density, its reciprocal and pressure.
struct Target {
  float x, y, z, vx, vy, vz, rho, ir, p;
};

template <int Dim>
Target make_target(const ParticleView& p, std::size_t a, const double o[3], const sph::TaitEos& eos) {
  const float rho = p.rho[a];
  return {float(p.x[a] - o[0]), Dim == 3 ? float(p.y[a] - o[1]) : 0.f, float(p.z[a] - o[2]),
          p.vx[a], Dim == 3 ? p.vy[a] : 0.f, p.vz[a], rho, 1.f / rho, eos.pressure(rho)};
}

template <int Dim, bool Laminar, bool FromWall, bool NoSlip, bool NormalOnly, class Kernel>
[[gnu::always_inline]] inline void fluid_from_block(const Constants& k, const Kernel& kern, const Block& blk, const Target& t,
                             ChunkList& reach, Sums& s) {
  const float mb = FromWall ? k.m_wall : k.m_fluid;
  // The density diffusion options enter as 0/1 weights rather than branches, so the loop has no
  // control flow and vectorises.
  const float w_diff = (k.diffusion != DiffusionType::none && (!FromWall || k.diffusion_with_walls)) ? 1.f : 0.f;
  const float w_hyd = k.diffusion == DiffusionType::fourtakas ? 1.f : 0.f;
  // Local copies: loop-invariant scalars and restrict pointers the vectoriser can rely on.
  const float* __restrict bx = blk.x.data(); const float* __restrict by = blk.y.data();
  const float* __restrict bz = blk.z.data(); const float* __restrict bvx = blk.vx.data();
  const float* __restrict bvy = blk.vy.data(); const float* __restrict bvz = blk.vz.data();
  const float* __restrict brho = blk.rho.data(); const float* __restrict bir = blk.ir.data();
  const float* __restrict bp = blk.p.data();
  const float* __restrict bnx = blk.nx.data(); const float* __restrict bny = blk.ny.data();
  const float* __restrict bnz = blk.nz.data(); const float* __restrict bd = blk.d.data();
  const Kernel kl = kern;
  const float r2max = k.r2max;
  const float xa = t.x, ya = t.y, za = t.z, vxa = t.vx, vya = t.vy, vza = t.vz;
  const float rhoa = t.rho, ira = t.ir, pa = t.p;
  LaneSums ls;
  float* __restrict lx = ls.ax; float* __restrict ly = ls.ay; float* __restrict lz = ls.az;
  float* __restrict lr = ls.ar; float* __restrict lv = ls.visc; unsigned* __restrict lc_ = ls.cnt;
  const std::size_t lanes = for_lanes_in_reach<Dim>(blk, xa, ya, za, r2max, reach,
                                                    [&](std::size_t l, std::size_t j) __attribute__((always_inline)) {
    const LaneGeometry lg = lane_geometry<Dim>(kl, xa, ya, za, bx[j], by[j], bz[j], r2max);
    sph::PairParticle b{0.f, 0.f, 0.f, bvx[j], Dim == 3 ? bvy[j] : 0.f, bvz[j], brho[j], bir[j], bp[j]};
    if constexpr (NoSlip || NormalOnly) { b.nx = bnx[j]; b.ny = bny[j]; b.nz = bnz[j]; b.d = bd[j]; }
    const sph::PairGeometry g{lg.dx, lg.dy, lg.dz, lg.r2, lg.fw};
    const sph::FluidPairTerms f = sph::fluid_pair_terms<Dim, Laminar, FromWall, NoSlip, NormalOnly>(
        k, mb, w_diff, w_hyd, g, {xa, ya, za, vxa, vya, vza, rhoa, ira, pa}, b);
    const float vmax = lv[l], vin = lg.in ? f.vdt : 0.f;
    lv[l] = vin > vmax ? vin : vmax; // on values: std::max on references is a select of addresses
    float fx, fy, fz;
    sph::fluid_pair_acceleration<Laminar>(f, g, fx, fy, fz);
    lx[l] += fx;
    ly[l] += fy;
    lz[l] += fz;
    lr[l] += f.ar;
    lc_[l] += lg.in ? 1u : 0u;
  });
  ls.fold_into(s, lanes);
}

// Continuity of a wall particle (DBC) from a block of fluid neighbours.
template <int Dim, class Kernel>
[[gnu::always_inline]] inline void wall_from_block(const Constants& k, const Kernel& kern, const Block& blk, const Target& t,
                                                   ChunkList& reach, Sums& s) {
  const float* __restrict bx = blk.x.data(); const float* __restrict by = blk.y.data();
  const float* __restrict bz = blk.z.data(); const float* __restrict bvx = blk.vx.data();
  const float* __restrict bvy = blk.vy.data(); const float* __restrict bvz = blk.vz.data();
  const float* __restrict bir = blk.ir.data();
  const Kernel kl = kern;
  const float r2max = k.r2max;
  const float xa = t.x, ya = t.y, za = t.z, vxa = t.vx, vya = t.vy, vza = t.vz, rhoa = t.rho;
  LaneSums ls;
  float* __restrict lr = ls.ar; float* __restrict lv = ls.visc; unsigned* __restrict lc_ = ls.cnt;
  const std::size_t lanes = for_lanes_in_reach<Dim>(blk, xa, ya, za, r2max, reach,
                                                    [&](std::size_t l, std::size_t j) __attribute__((always_inline)) {
    const LaneGeometry lg = lane_geometry<Dim>(kl, xa, ya, za, bx[j], by[j], bz[j], r2max);
    const sph::WallPairTerms w = sph::wall_pair_terms<Dim>(
        k, {lg.dx, lg.dy, lg.dz, lg.r2, lg.fw}, {xa, ya, za, vxa, vya, vza, rhoa, 0.f, 0.f},
        {0.f, 0.f, 0.f, bvx[j], Dim == 3 ? bvy[j] : 0.f, bvz[j], 0.f, bir[j], 0.f});
    const float vmax = lv[l], vin = lg.in ? w.vdt : 0.f;
    lv[l] = vin > vmax ? vin : vmax; // on values: std::max on references is a select of addresses
    lr[l] += w.ar;
    lc_[l] += lg.in ? 1u : 0u;
  });
  ls.fold_into(s, lanes);
}

template <int Dim, bool Laminar, class Kernel>
InteractionStats run(const PhysicsParams& prm, const Kernel& kern, const InteractionInput& in,
                     const InteractionOutput& out) {
  Constants k = make_constants(prm);
  k.morris = k.morris && in.walls.nx != nullptr; // no surface data (e.g. no walls): plain DBC
  k.normal_viscosity = k.normal_viscosity && in.walls.nx != nullptr;
  const bool surfaces = k.morris || k.normal_viscosity;
  const ParticleView p = in.p;
  // The walls as the pair terms see them: with mDBC, at the slip mode's velocity.
  ParticleView pw = p;
  if (in.wall_vx) {
    pw.vx = const_cast<float*>(in.wall_vx); pw.vy = const_cast<float*>(in.wall_vy); pw.vz = const_cast<float*>(in.wall_vz);
  }
  const bool wall_continuity = prm.boundary == BoundaryModel::dbc;
  const std::size_t nb = in.n_boundary;
  const CellGrid& grid = *in.grid;
  const std::uint32_t* fb = in.fluid_cells->begin.data();
  const std::uint32_t* wb = in.wall_cells->begin.data();
  const long ncell = long(grid.cell_count());
  float max_visc = 0.f;
  std::uint64_t pairs = 0, lanes = 0;

  // Threads take cells (each particle's sums are computed by one thread in a fixed order, so the
  // result does not depend on the schedule).
#pragma omp parallel reduction(max : max_visc) reduction(+ : pairs, lanes)
  {
    Block fluid_blk, wall_blk;
    ChunkList reach;
#pragma omp for schedule(dynamic, 32)
    for (long cl = 0; cl < ncell; ++cl) {
      const auto c = std::uint32_t(cl);
      const std::size_t f0 = nb + fb[c], f1 = nb + fb[c + 1];
      const std::size_t w0 = nb > 0 ? wb[c] : 0, w1 = nb > 0 ? wb[c + 1] : 0;
      if (f0 == f1 && w0 == w1) continue;
      if (in.skip_column && in.skip_column[c % std::uint32_t(grid.n[0])]) continue;
      const int rest = int(c / std::uint32_t(grid.n[0]));
      const int ic[3] = {int(c % std::uint32_t(grid.n[0])), rest % grid.n[1], rest / grid.n[1]};
      const double o[3] = {grid.origin[0] + ic[0] * grid.cell[0], grid.origin[1] + ic[1] * grid.cell[1],
                           grid.origin[2] + ic[2] * grid.cell[2]};
      fill_block<Dim>(fluid_blk, grid, ic, *in.fluid_cells, nb, p, k.eos, o);
      if (f1 > f0 && nb > 0)
        fill_block<Dim>(wall_blk, grid, ic, *in.wall_cells, 0, pw, k.eos, o, surfaces ? &in.walls : nullptr);
      for (std::size_t a = f0; a < f1; ++a) {
        // Buffers (open boundaries', refinement levels') are held at given values: their sums
        // would be thrown away (they stay in the blocks as neighbours). The device skips them too.
        if (is_buffer(p.kind[a])) {
          out.ax[a] = out.ay[a] = out.az[a] = out.drho[a] = 0.f;
          continue;
        }
        const Target t = make_target<Dim>(p, a, o, k.eos);
        Sums s;
        fluid_from_block<Dim, Laminar, false, false, false>(k, kern, fluid_blk, t, reach, s);
        if (nb > 0 && k.normal_viscosity)
          fluid_from_block<Dim, Laminar, true, false, true>(k, kern, wall_blk, t, reach, s);
        else if (nb > 0 && k.morris)
          fluid_from_block<Dim, Laminar, true, Laminar, false>(k, kern, wall_blk, t, reach, s); // morris implies laminar
        else if (nb > 0)
          fluid_from_block<Dim, Laminar, true, false, false>(k, kern, wall_blk, t, reach, s);
        out.ax[a] = s.ax;
        out.ay[a] = s.ay;
        out.az[a] = s.az;
        out.drho[a] = s.ar;
        max_visc = std::max(max_visc, s.visc);
        pairs += s.pairs;
        lanes += s.lanes;
      }
      // Wall particles (DBC): continuity only, from fluid neighbours; positions are prescribed.
      for (std::size_t a = w0; a < w1; ++a) {
        Sums s;
        const Target t = make_target<Dim>(pw, a, o, k.eos);
        if (fluid_blk.n > 0 && wall_continuity) wall_from_block<Dim>(k, kern, fluid_blk, t, reach, s);
        out.ax[a] = out.ay[a] = out.az[a] = 0.f;
        if (in.body && in.body[a] != 0 && fluid_blk.n > 0) {
          // A floating body's particle: the fluid's pressure and viscous pull on it, the mirror of
          // what it exerts on the fluid (seed eq. 11).
          Sums f;
          fluid_from_block<Dim, Laminar, false, false, false>(k, kern, fluid_blk, t, reach, f);
          out.ax[a] = f.ax;
          out.ay[a] = f.ay;
          out.az[a] = f.az;
        }
        out.drho[a] = s.ar;
        max_visc = std::max(max_visc, s.visc);
        pairs += s.pairs;
        lanes += s.lanes;
      }
    }
  }
  return {max_visc, pairs, lanes};
}

} // namespace

InteractionStats compute_interactions(const PhysicsParams& prm, const InteractionInput& in,
                                      const InteractionOutput& out) {
  const bool wendland = prm.kernel == sph::KernelType::wendland;
  const bool laminar = prm.viscosity == ViscosityType::laminar;
  auto with = [&]<int Dim>(auto kernel) {
    return laminar ? run<Dim, true>(prm, kernel, in, out) : run<Dim, false>(prm, kernel, in, out);
  };
  if (prm.dim == 2) {
    if (wendland) return with.template operator()<2>(sph::WendlandKernel::make(2, prm.h));
    return with.template operator()<2>(sph::CubicSplineKernel::make(2, prm.h));
  }
  if (wendland) return with.template operator()<3>(sph::WendlandKernel::make(3, prm.h));
  return with.template operator()<3>(sph::CubicSplineKernel::make(3, prm.h));
}

} // namespace froude::cpu::FROUDE_ISA_NS
