#pragma once
// The kernel moments of the fluid around a point x (a ghost node): the sums whose solve is the
// first-order corrected interpolation of Liu and Liu (2006) at x,
//   [w   wr ] [f     ]   [fw  ]
//   [fr  frr] [grad f] = [ffr ]      w = sum W V, wr = sum r W V, fr = sum F V r, frr = sum F V r r^T,
// over the fluid particles j within the support (r = x_j - x, grad W = F r, V = m / rho_j), for the
// density (as its departure from rho0, so that float sums keep its digits) and, zeroth order
// (Shepard), the velocity. Plain data: the CPU backend's block loops fill it (one lane sum each),
// boundaries/ solves it.
#include <cstdint>

#include "froude/sph/host_device.hpp"

namespace froude::sph {

struct KernelMoments {
  float w = 0;
  float wr[3] = {0, 0, 0};
  float fr[3] = {0, 0, 0};
  float frr[6] = {0, 0, 0, 0, 0, 0}; // xx, xy, xz, yy, yz, zz
  float rho_w = 0;                   // sum (rho_j - rho0) W V
  float rho_fr[3] = {0, 0, 0};       // sum (rho_j - rho0) F V r
  float v_w[3] = {0, 0, 0};          // sum v_j W V
  std::uint32_t count = 0;           // neighbours within the support
};

// Index of r_p r_q in KernelMoments::frr.
FROUDE_HD constexpr int frr_index(int p, int q) {
  const int a = p < q ? p : q, b = p < q ? q : p;
  return a == 0 ? b : (a == 1 ? 2 + b : 5);
}

} // namespace froude::sph
