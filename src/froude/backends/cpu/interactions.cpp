#include "froude/backends/cpu/interactions.hpp"

#include <algorithm>
#include <cmath>

#include "froude/sph/pair_terms.hpp"

namespace froude::cpu {
namespace {

// Calls visit(first, last) for the contiguous index ranges (one per cell row ix-1..ix+1) of the
// cells around cell `c`; `ranges` offsets are shifted by `base`.
template <int Dim, class Visit>
inline void for_each_neighbour_row(const CellGrid& g, std::uint32_t c, const CellRanges& ranges,
                                   std::size_t base, Visit&& visit) {
  const int nx = g.n[0], ny = g.n[1], nz = g.n[2];
  const int ix = int(c % std::uint32_t(nx));
  const int rest = int(c / std::uint32_t(nx));
  const int iy = rest % ny;
  const int iz = rest / ny;
  const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, nx - 1);
  const std::uint32_t* begin = ranges.begin.data();
  for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, nz - 1); ++z) {
    const int ylo = Dim == 3 ? std::max(iy - 1, 0) : 0;
    const int yhi = Dim == 3 ? std::min(iy + 1, ny - 1) : 0;
    for (int y = ylo; y <= yhi; ++y) {
      const std::uint32_t row = std::uint32_t(nx * (y + ny * z));
      const std::uint32_t first = begin[row + std::uint32_t(x0)];
      const std::uint32_t last = begin[row + std::uint32_t(x1) + 1];
      if (first < last) visit(base + first, base + last);
    }
  }
}

struct Constants {
  float r2max, eta2, h, c0, alpha, nu, wall_visc, dhc2, rho0, inv_b, inv_gamma;
  float m_fluid, m_wall;
  float g[3];
  bool laminar;
  DiffusionType diffusion;
  bool diffusion_with_walls;
};

Constants make_constants(const PhysicsParams& prm) {
  Constants k{};
  const float h = float(prm.h);
  k.r2max = 4.f * h * h;
  k.eta2 = prm.eta2;
  k.h = h;
  k.c0 = prm.eos.c0;
  k.alpha = prm.alpha;
  k.nu = prm.nu;
  k.wall_visc = prm.wall_viscosity_factor;
  k.dhc2 = 2.f * prm.delta * h * prm.eos.c0;
  k.rho0 = prm.eos.rho0;
  k.inv_b = 1.f / prm.eos.b;
  k.inv_gamma = 1.f / prm.eos.gamma;
  k.m_fluid = prm.mass_fluid;
  k.m_wall = prm.mass_boundary;
  for (int a = 0; a < 3; ++a) k.g[a] = prm.gravity[a];
  k.laminar = prm.viscosity == ViscosityType::laminar;
  k.diffusion = prm.diffusion;
  k.diffusion_with_walls = prm.diffusion_with_walls;
  return k;
}

template <int Dim, class Kernel>
InteractionStats run(const PhysicsParams& prm, const Kernel& kern, const InteractionInput& in,
                     const InteractionOutput& out) {
  const Constants k = make_constants(prm);
  const ParticleView p = in.p;
  const float* press = in.press;
  const std::size_t nb = in.n_boundary;
  const std::size_t n = in.n;
  const CellGrid& grid = *in.grid;
  float max_visc = 0.f;
  std::uint64_t pairs = 0;

  // Fluid particles: all terms from fluid and wall neighbours.
#pragma omp parallel for schedule(static) reduction(max : max_visc) reduction(+ : pairs)
  for (std::size_t a = nb; a < n; ++a) {
    const double xa = p.x[a], ya = p.y[a], za = p.z[a];
    const float vxa = p.vx[a], vya = p.vy[a], vza = p.vz[a];
    const float rhoa = p.rho[a], pa = press[a];
    float acx = 0.f, acy = 0.f, acz = 0.f, ar = 0.f, visc = 0.f;
    std::uint64_t np = 0;

    // from_wall selects the wall-specific factors; everything else is the same pair.
    auto pair = [&](std::size_t b, bool from_wall) {
      const float dx = float(xa - p.x[b]);
      const float dy = Dim == 3 ? float(ya - p.y[b]) : 0.f;
      const float dz = float(za - p.z[b]);
      const float r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= k.r2max || r2 < 1e-18f) return;
      ++np;
      const float fw = kern.grad_factor(std::sqrt(r2));
      const float dvx = vxa - p.vx[b], dvy = Dim == 3 ? vya - p.vy[b] : 0.f, dvz = vza - p.vz[b];
      const float vr = dvx * dx + dvy * dy + dvz * dz;
      const float rhob = p.rho[b];
      const float mb = from_wall ? k.m_wall : k.m_fluid;
      const float vfac = from_wall ? k.wall_visc : 1.f;
      visc = std::max(visc, std::fabs(k.h * vr / (r2 + k.eta2)));
      float coef = sph::pressure_coefficient(pa, press[b], rhoa, rhob, mb);
      if (!k.laminar)
        coef += vfac * sph::artificial_viscosity_coefficient(vr, r2, k.eta2, k.h, k.alpha, k.c0,
                                                             0.5f * (rhoa + rhob), mb);
      acx += coef * fw * dx;
      acy += coef * fw * dy;
      acz += coef * fw * dz;
      if (k.laminar) {
        const float lc = vfac * sph::laminar_viscosity_coefficient(r2, k.eta2, fw, k.nu, rhoa, rhob, mb);
        acx += lc * dvx;
        acy += lc * dvy;
        acz += lc * dvz;
      }
      ar += sph::continuity_term(fw * vr, rhoa, rhob, mb);
      if (k.diffusion != DiffusionType::none && (!from_wall || k.diffusion_with_walls)) {
        float rho_h = 0.f;
        if (k.diffusion == DiffusionType::fourtakas) {
          const float gr = k.g[0] * dx + k.g[1] * dy + k.g[2] * dz;
          rho_h = sph::hydrostatic_density_difference(gr, k.rho0, k.inv_b, k.inv_gamma);
        }
        ar += sph::density_diffusion_term(k.dhc2, rhoa, rhob, rho_h, fw, r2, k.eta2, mb);
      }
    };

    const std::uint32_t c = in.fluid_cell[a - nb];
    for_each_neighbour_row<Dim>(grid, c, *in.fluid_cells, nb, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t b = b0; b < b1; ++b) pair(b, false);
    });
    if (nb > 0)
      for_each_neighbour_row<Dim>(grid, c, *in.wall_cells, 0, [&](std::size_t b0, std::size_t b1) {
        for (std::size_t b = b0; b < b1; ++b) pair(b, true);
      });
    out.ax[a] = acx;
    out.ay[a] = acy;
    out.az[a] = acz;
    out.drho[a] = ar;
    max_visc = std::max(max_visc, visc);
    pairs += np;
  }

  // Wall particles (DBC): continuity only, from fluid neighbours; their positions are prescribed.
#pragma omp parallel for schedule(static) reduction(max : max_visc) reduction(+ : pairs)
  for (std::size_t a = 0; a < nb; ++a) {
    const double xa = p.x[a], ya = p.y[a], za = p.z[a];
    const float vxa = p.vx[a], vya = p.vy[a], vza = p.vz[a];
    const float rhoa = p.rho[a];
    float ar = 0.f, visc = 0.f;
    std::uint64_t np = 0;
    const std::uint32_t c = grid.cell_of(xa, ya, za);
    for_each_neighbour_row<Dim>(grid, c, *in.fluid_cells, nb, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t b = b0; b < b1; ++b) {
        const float dx = float(xa - p.x[b]);
        const float dy = Dim == 3 ? float(ya - p.y[b]) : 0.f;
        const float dz = float(za - p.z[b]);
        const float r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= k.r2max || r2 < 1e-18f) continue;
        ++np;
        const float fw = kern.grad_factor(std::sqrt(r2));
        const float vr = (vxa - p.vx[b]) * dx + (Dim == 3 ? (vya - p.vy[b]) * dy : 0.f) + (vza - p.vz[b]) * dz;
        visc = std::max(visc, std::fabs(k.h * vr / (r2 + k.eta2)));
        ar += sph::continuity_term(fw * vr, rhoa, p.rho[b], k.m_fluid);
      }
    });
    out.ax[a] = out.ay[a] = out.az[a] = 0.f;
    out.drho[a] = ar;
    max_visc = std::max(max_visc, visc);
    pairs += np;
  }
  return {max_visc, pairs};
}

} // namespace

InteractionStats compute_interactions(const PhysicsParams& prm, const InteractionInput& in,
                                      const InteractionOutput& out) {
  const bool wendland = prm.kernel == sph::KernelType::wendland;
  if (prm.dim == 2) {
    if (wendland) return run<2>(prm, sph::WendlandKernel::make(2, prm.h), in, out);
    return run<2>(prm, sph::CubicSplineKernel::make(2, prm.h), in, out);
  }
  if (wendland) return run<3>(prm, sph::WendlandKernel::make(3, prm.h), in, out);
  return run<3>(prm, sph::CubicSplineKernel::make(3, prm.h), in, out);
}

} // namespace froude::cpu
