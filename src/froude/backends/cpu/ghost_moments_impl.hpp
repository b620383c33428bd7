// The ghost nodes' kernel moments (ghost_moments.hpp), compiled once per instruction set after
// interactions_impl.hpp, whose blocks, chunk lists and lane loop they share.
#include "froude/backends/cpu/ghost_moments.hpp"

namespace froude::cpu::FROUDE_ISA_NS {
namespace {

// Per-lane partial sums of the moments, folded once per ghost in a fixed lane order (the same
// sums on every instruction set and thread count).
struct GhostLaneSums {
  alignas(64) float w[kPad] = {};
  alignas(64) float wr[3][kPad] = {}, fr[3][kPad] = {}, frr[6][kPad] = {};
  alignas(64) float rho_w[kPad] = {}, rho_fr[3][kPad] = {}, v_w[3][kPad] = {};
  alignas(64) unsigned cnt[kPad] = {};

  void fold_into(sph::KernelMoments& m) const {
    for (std::size_t l = 0; l < kPad; ++l) {
      m.w += w[l];
      m.rho_w += rho_w[l];
      for (int a = 0; a < 3; ++a) {
        m.wr[a] += wr[a][l]; m.fr[a] += fr[a][l]; m.rho_fr[a] += rho_fr[a][l]; m.v_w[a] += v_w[a][l];
      }
      for (int k = 0; k < 6; ++k) m.frr[k] += frr[k][l];
      m.count += cnt[l];
    }
  }
};

template <int Dim, class Kernel>
void ghost_moments_run(const PhysicsParams& prm, const Kernel& kern, const GhostInput& in, sph::KernelMoments* out) {
  const CellGrid& grid = *in.grid;
  const std::uint32_t* gb = in.ghost_cells->begin.data();
  const long ncell = long(grid.cell_count());
  const sph::TaitEos eos = prm.eos;
  const float r2max = float(prm.support() * prm.support());
  const float mass = prm.mass_fluid, rho0 = eos.rho0;
#pragma omp parallel
  {
    Block blk;
    ChunkList reach;
#pragma omp for schedule(dynamic, 32)
    for (long cl = 0; cl < ncell; ++cl) {
      const auto c = std::uint32_t(cl);
      if (gb[c] == gb[c + 1]) continue;
      const int rest = int(c / std::uint32_t(grid.n[0]));
      const int ic[3] = {int(c % std::uint32_t(grid.n[0])), rest % grid.n[1], rest / grid.n[1]};
      const double o[3] = {grid.origin[0] + ic[0] * grid.cell[0], grid.origin[1] + ic[1] * grid.cell[1],
                           grid.origin[2] + ic[2] * grid.cell[2]};
      fill_block<Dim>(blk, grid, ic, *in.fluid_cells, in.n_boundary, in.p, eos, o);
      const float* __restrict bx = blk.x.data(); const float* __restrict by = blk.y.data();
      const float* __restrict bz = blk.z.data(); const float* __restrict bvx = blk.vx.data();
      const float* __restrict bvy = blk.vy.data(); const float* __restrict bvz = blk.vz.data();
      const float* __restrict brho = blk.rho.data(); const float* __restrict bir = blk.ir.data();
      for (std::uint32_t k = gb[c]; k < gb[c + 1]; ++k) {
        sph::KernelMoments m;
        if (blk.n > 0) {
          const float xg = float(in.gx[k] - o[0]), yg = Dim == 3 ? float(in.gy[k] - o[1]) : 0.f,
                      zg = float(in.gz[k] - o[2]);
          GhostLaneSums ls;
          // Local copies and restrict pointers, as in the pair pass: a kernel or an aggregate reached
          // by reference inside the `omp simd` loop made GCC 12 run it one lane at a time.
          const Kernel kl = kern;
          const float r2m = r2max, mf = mass, r0 = rho0;
          float* __restrict lw = ls.w; float* __restrict lrw = ls.rho_w;
          float* __restrict lvx = ls.v_w[0]; float* __restrict lvy = ls.v_w[1]; float* __restrict lvz = ls.v_w[2];
          float* __restrict lwx = ls.wr[0]; float* __restrict lwy = ls.wr[1]; float* __restrict lwz = ls.wr[2];
          float* __restrict lfx = ls.fr[0]; float* __restrict lfy = ls.fr[1]; float* __restrict lfz = ls.fr[2];
          float* __restrict lrx = ls.rho_fr[0]; float* __restrict lry = ls.rho_fr[1]; float* __restrict lrz = ls.rho_fr[2];
          float* __restrict lxx = ls.frr[0]; float* __restrict lxy = ls.frr[1]; float* __restrict lxz = ls.frr[2];
          float* __restrict lyy = ls.frr[3]; float* __restrict lyz = ls.frr[4]; float* __restrict lzz = ls.frr[5];
          unsigned* __restrict lc = ls.cnt;
          for_lanes_in_reach<Dim>(blk, xg, yg, zg, r2m, reach, [&](std::size_t l, std::size_t j) __attribute__((always_inline)) {
            const float rx = bx[j] - xg, ry = Dim == 3 ? by[j] - yg : 0.f, rz = bz[j] - zg; // r = x_j - x_ghost
            const float r2 = rx * rx + ry * ry + rz * rz;
            const bool inside = r2 < r2m;
            const float d = std::sqrt(r2), vol = mf * bir[j];
            const float w_any = kl.w(d), f_any = kl.grad_factor(d); // every lane computes, then selects
            const float w = inside ? w_any * vol : 0.f;
            const float f = inside ? f_any * vol : 0.f;
            const float dr = brho[j] - r0;
            lw[l] += w;
            lrw[l] += dr * w;
            lvx[l] += bvx[j] * w; lvy[l] += bvy[j] * w; lvz[l] += bvz[j] * w;
            lwx[l] += rx * w; lwz[l] += rz * w;
            lfx[l] += rx * f; lfz[l] += rz * f;
            lrx[l] += dr * f * rx; lrz[l] += dr * f * rz;
            lxx[l] += f * rx * rx; lxz[l] += f * rx * rz; lzz[l] += f * rz * rz;
            if constexpr (Dim == 3) {
              lwy[l] += ry * w;
              lfy[l] += ry * f;
              lry[l] += dr * f * ry;
              lxy[l] += f * rx * ry; lyy[l] += f * ry * ry; lyz[l] += f * ry * rz;
            }
            lc[l] += inside ? 1u : 0u;
          });
          ls.fold_into(m);
        }
        out[k] = m;
      }
    }
  }
}

} // namespace

void compute_ghost_moments(const PhysicsParams& prm, const GhostInput& in, sph::KernelMoments* out) {
  const bool wendland = prm.kernel == sph::KernelType::wendland;
  if (prm.dim == 2) {
    if (wendland) return ghost_moments_run<2>(prm, sph::WendlandKernel::make(2, prm.h), in, out);
    return ghost_moments_run<2>(prm, sph::CubicSplineKernel::make(2, prm.h), in, out);
  }
  if (wendland) return ghost_moments_run<3>(prm, sph::WendlandKernel::make(3, prm.h), in, out);
  return ghost_moments_run<3>(prm, sph::CubicSplineKernel::make(3, prm.h), in, out);
}

} // namespace froude::cpu::FROUDE_ISA_NS
