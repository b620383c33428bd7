#pragma once
// The pair terms of weakly compressible SPH (seed eqs. 4-6 with the corrections listed in
// DESIGN.md). Each returns the contribution of neighbour b to particle a; r_ab = r_a - r_b,
// v_ab = v_a - v_b, grad_a W_ab = fw * r_ab. No loops, no allocation: the CPU driver and a
// future GPU driver call exactly these.
//
// Divisions are the slowest vector instructions, so the terms take reciprocals the driver forms
// once: 1/rho of each particle (once per particle, not per pair) and, per pair, one reciprocal
// shared by 1/(r^2 + eta^2) and 1/(rho_a + rho_b) (pair_reciprocals). The terms take the two
// reciprocals as plain floats: an aggregate passed to a function inside an `omp simd` loop becomes
// addressable before inlining, and GCC 12 then runs the loop one lane at a time (it did, 3x slower),
// unless the function is forced inline (FROUDE_HD_INLINE, as fluid_pair.hpp's composition is).
#include "froude/sph/host_device.hpp"

namespace froude::sph {

struct PairReciprocals {
  float r2eta;   // 1 / (r^2 + eta^2)
  float rho_sum; // 1 / (rho_a + rho_b)
};

// Both reciprocals from a single division: 1/(A B) times B and times A.
FROUDE_HD PairReciprocals pair_reciprocals(float r2, float eta2, float rho_a, float rho_b) {
  const float a = r2 + eta2, b = rho_a + rho_b;
  const float inv = 1.f / (a * b);
  return {inv * b, inv * a};
}

// Coefficient of the pressure force: dv_a/dt += -m_b (P_a + P_b) / (rho_a rho_b) grad_a W.
FROUDE_HD float pressure_coefficient(float p_a, float p_b, float inv_rho_a, float inv_rho_b, float m_b) {
  return -m_b * (p_a + p_b) * (inv_rho_a * inv_rho_b);
}

// Artificial viscosity Pi_ab of Monaghan (1992), seed eq. 6 with r^2 + eta^2 in the
// denominator and rho_ab = (rho_a + rho_b) / 2: returns the coefficient c with
// dv_a/dt += c grad_a W (zero when separating).
FROUDE_HD float artificial_viscosity_coefficient(float vr, float inv_r2eta, float inv_rho_sum, float h,
                                                 float alpha, float c_ab, float m_b) {
  const float mu = h * vr * inv_r2eta;
  const float value = 2.f * m_b * alpha * c_ab * mu * inv_rho_sum; // = -m_b Pi_ab
  return vr < 0.f ? value : 0.f; // computed, then selected: no branch in the loop
}

// Laminar viscosity of Lo and Shao (2002): dv_a/dt += c v_ab, c returned (r_ab . grad W = fw r^2).
FROUDE_HD float laminar_viscosity_coefficient(float r2, float inv_r2eta, float inv_rho_sum, float fw, float nu,
                                              float m_b) {
  return m_b * 4.f * nu * fw * r2 * (inv_rho_sum * inv_r2eta);
}

// Continuity (seed eq. 5, first term): drho_a/dt += rho_a m_b / rho_b v_ab . grad_a W.
FROUDE_HD float continuity_term(float vdotgrad, float rho_a, float inv_rho_b, float m_b) {
  return m_b * vdotgrad * rho_a * inv_rho_b;
}

// Density diffusion (seed eq. 5, second term, corrected form):
// drho_a/dt += -2 delta h c0 [(rho_b - rho_a) - rhoH_ab] (r_ab . grad_a W) / (r^2 + eta2) m_b / rho_b.
// rhoH_ab = 0 gives Molteni-Colagrossi; the hydrostatic difference gives Fourtakas et al. (2019).
FROUDE_HD float density_diffusion_term(float delta_h_c0_2, float rho_a, float rho_b, float inv_rho_b,
                                       float rho_h_ab, float fw, float r2, float inv_r2eta,
                                       float m_b) {
  const float rdotgrad = fw * r2;
  return -delta_h_c0_2 * ((rho_b - rho_a) - rho_h_ab) * rdotgrad * inv_r2eta * m_b * inv_rho_b;
}

// Hydrostatic density difference rho_b - rho_a of a still column between a and b:
// rho0 [(1 + x)^(1/gamma) - 1] with x = -rho0 g.r_ab / B. Within a kernel support x is of order
// 1e-4, so the binomial series to second order is exact in float and avoids a pow per pair.
FROUDE_HD float hydrostatic_density_difference(float g_dot_rab, float rho0, float inv_b,
                                               float inv_gamma) {
  const float x = -rho0 * g_dot_rab * inv_b;
  return rho0 * x * inv_gamma * (1.f + 0.5f * (inv_gamma - 1.f) * x);
}

} // namespace froude::sph
