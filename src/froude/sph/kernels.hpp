#pragma once
// Smoothing kernels with compact support 2h. Each kernel gives W(r) and the factor F(r) with
// grad_a W_ab = F(r_ab) * r_ab, the form every pair term needs (no division by r in the loops).
#include <cmath>
#include <numbers>

#include "froude/sph/host_device.hpp"

namespace froude::sph {

enum class KernelType { wendland, cubic_spline };

// Quintic Wendland (Wendland 1995): W = aD (1 - q/2)^4 (2q + 1), 0 <= q <= 2.
struct WendlandKernel {
  float h = 1;
  float norm = 0;      // aD
  float grad_norm = 0; // -5 aD / h^2, so that F = grad_norm (1 - q/2)^3
  float inv_h = 1;

  static WendlandKernel make(int dim, double h_) {
    WendlandKernel k;
    const double a = dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h_ * h_)
                              : 21.0 / (16.0 * std::numbers::pi * h_ * h_ * h_);
    k.h = float(h_);
    k.norm = float(a);
    k.grad_norm = float(-5.0 * a / (h_ * h_));
    k.inv_h = float(1.0 / h_);
    return k;
  }
  FROUDE_HD float w(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    const float t2 = t * t;
    return norm * t2 * t2 * (2.f * q + 1.f);
  }
  FROUDE_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    return grad_norm * t * t * t;
  }
};

// Cubic spline (Monaghan and Lattanzio 1985), support 2h.
struct CubicSplineKernel {
  float h = 1;
  float norm = 0; // aD
  float inv_h = 1;

  static CubicSplineKernel make(int dim, double h_) {
    CubicSplineKernel k;
    const double a = dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h_ * h_)
                              : 1.0 / (std::numbers::pi * h_ * h_ * h_);
    k.h = float(h_);
    k.norm = float(a);
    k.inv_h = float(1.0 / h_);
    return k;
  }
  FROUDE_HD float w(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    if (q < 1.f) return norm * (1.f - 1.5f * q * q + 0.75f * q * q * q);
    const float t = 2.f - q;
    return norm * 0.25f * t * t * t;
  }
  // dW/dr / r, with dW/dq = aD (-3q + 2.25 q^2) for q < 1 and -0.75 aD (2 - q)^2 beyond.
  FROUDE_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f || r <= 0.f) return 0.f;
    const float inv_rh = inv_h / r;
    if (q < 1.f) return norm * (-3.f * q + 2.25f * q * q) * inv_rh;
    const float t = 2.f - q;
    return -0.75f * norm * t * t * inv_rh;
  }
};

} // namespace froude::sph
