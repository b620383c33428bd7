#pragma once
// Tait equation of state, P = B ((rho / rho0)^gamma - 1), B = c0^2 rho0 / gamma (seed eq. 7).
#include <cmath>

#include "froude/sph/host_device.hpp"

namespace froude::sph {

struct TaitEos {
  float rho0 = 1000.f;
  float c0 = 10.f;
  float gamma = 7.f;
  float b = 0.f; // c0^2 rho0 / gamma

  static TaitEos make(double rho0_, double c0_, double gamma_ = 7.0) {
    TaitEos e;
    e.rho0 = float(rho0_);
    e.c0 = float(c0_);
    e.gamma = float(gamma_);
    e.b = float(c0_ * c0_ * rho0_ / gamma_);
    return e;
  }
  FROUDE_HD float pressure(float rho) const {
    if (gamma == 7.f) return pressure_gamma7(rho);
    return b * (std::pow(rho / rho0, gamma) - 1.f);
  }
  // The common gamma = 7 without a branch or pow, for loops that must vectorise.
  FROUDE_HD float pressure_gamma7(float rho) const {
    const float r = rho / rho0;
    const float r2 = r * r;
    return b * (r2 * r2 * r2 * r - 1.f);
  }
  FROUDE_HD double density(double p) const {
    return double(rho0) * std::pow(1.0 + p / double(b), 1.0 / double(gamma));
  }
};

} // namespace froude::sph
