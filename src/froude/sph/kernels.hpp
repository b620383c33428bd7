#pragma once
// Smoothing kernels with compact support 2h. Each kernel gives W(r) and the factor F(r) with
// grad_a W_ab = F(r_ab) * r_ab, the form every pair term needs (no division by r in the loops).
#include <algorithm>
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
  // Branch-free (t clamps to 0 outside the support) so that loops over neighbours vectorise.
  FROUDE_HD float w(float r) const {
    const float q = r * inv_h;
    const float t = std::max(0.f, 1.f - 0.5f * q);
    const float t2 = t * t;
    return norm * t2 * t2 * (2.f * q + 1.f);
  }
  FROUDE_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    const float t = std::max(0.f, 1.f - 0.5f * q);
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
    const float t = std::max(0.f, 2.f - q);
    const float inner = 1.f - 1.5f * q * q + 0.75f * q * q * q;
    return norm * (q < 1.f ? inner : 0.25f * t * t * t);
  }
  // dW/dr / r, with dW/dq = aD (-3q + 2.25 q^2) for q < 1 and -0.75 aD (2 - q)^2 beyond;
  // for q < 1 this is aD (-3 + 2.25 q) / h^2, finite at r = 0.
  FROUDE_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    const float t = std::max(0.f, 2.f - q);
    const float inner = norm * (-3.f + 2.25f * q) * inv_h * inv_h;
    const float outer = -0.75f * norm * t * t * inv_h / std::max(r, 1e-30f);
    return q < 1.f ? inner : outer;
  }
};

// Calls f with the kernel of the given type made for (dim, h): the one place a host loop picks
// its kernel, so that each loop is compiled for the kernel it runs (no switch per pair).
template <class F>
decltype(auto) with_kernel(KernelType type, int dim, double h, F&& f) {
  if (type == KernelType::wendland) return f(WendlandKernel::make(dim, h));
  return f(CubicSplineKernel::make(dim, h));
}

} // namespace froude::sph
