// Kernel normalisation and lattice consistency. Reference: a kernel integrates to one over its
// support (exactly, by construction of aD); on a regular lattice at h/dp = 2.5 the discrete sums
// sum_b W_ab V_b and -sum_b x_ab dW/dx V_b approximate 1 (Monaghan 2005, sec. 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "froude/sph/kernels.hpp"

using namespace froude::sph;

namespace {

// Radial quadrature of the kernel over its support: 2 pi r dr (2-D) or 4 pi r^2 dr (3-D),
// composite Simpson with many panels.
template <class K>
double integral(const K& k, int dim, double h) {
  const int n = 20000;
  const double R = 2 * h, dr = R / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double shell = dim == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
    s += w * shell * double(k.w(float(r)));
  }
  return s * dr / 3;
}

template <class K>
void lattice_sums(const K& k, int dim, double dp, double& sum_w, double& sum_grad) {
  const double h = double(k.h);
  const int m = int(std::ceil(2 * h / dp)) + 1;
  sum_w = 0;
  sum_grad = 0;
  const double vol = std::pow(dp, dim);
  for (int i = -m; i <= m; ++i)
    for (int j = (dim == 3 ? -m : 0); j <= (dim == 3 ? m : 0); ++j)
      for (int l = -m; l <= m; ++l) {
        const double x = i * dp, y = j * dp, z = l * dp;
        const double r = std::sqrt(x * x + y * y + z * z);
        sum_w += double(k.w(float(r))) * vol;
        // x_ab = -x (b at +x from a); dW/dx_a = F * x_ab, so -x_ab dW/dx = -x_ab^2 F.
        sum_grad += -(x * x) * double(k.grad_factor(float(r))) * vol;
      }
}

} // namespace

TEST(Kernels, WendlandIntegratesToOne) {
  for (int dim : {2, 3}) {
    const double h = 0.013;
    EXPECT_NEAR(integral(WendlandKernel::make(dim, h), dim, h), 1.0, 1e-6) << "dim " << dim;
  }
}

TEST(Kernels, CubicSplineIntegratesToOne) {
  for (int dim : {2, 3}) {
    const double h = 0.013;
    EXPECT_NEAR(integral(CubicSplineKernel::make(dim, h), dim, h), 1.0, 1e-6) << "dim " << dim;
  }
}

TEST(Kernels, LatticeSumsAtHOverDp2p5) {
  const double dp = 0.01, h = 2.5 * dp;
  for (int dim : {2, 3}) {
    double sw = 0, sg = 0;
    lattice_sums(WendlandKernel::make(dim, h), dim, dp, sw, sg);
    EXPECT_NEAR(sw, 1.0, 1e-3) << "Wendland dim " << dim;
    EXPECT_NEAR(sg, 1.0, 1e-3) << "Wendland dim " << dim;
    // The cubic spline's second derivative jumps at q = 1, so its discrete gradient sum
    // converges more slowly: 1.0017 (2-D) and 1.0024 (3-D) at h/dp = 2.5, within 1e-3 from h/dp = 3.
    lattice_sums(CubicSplineKernel::make(dim, h), dim, dp, sw, sg);
    EXPECT_NEAR(sw, 1.0, 1e-3) << "cubic dim " << dim;
    EXPECT_NEAR(sg, 1.0, 3e-3) << "cubic dim " << dim;
    lattice_sums(CubicSplineKernel::make(dim, 3.0 * dp), dim, dp, sw, sg);
    EXPECT_NEAR(sw, 1.0, 1e-3) << "cubic h/dp = 3, dim " << dim;
    EXPECT_NEAR(sg, 1.0, 1e-3) << "cubic h/dp = 3, dim " << dim;
  }
}

TEST(Kernels, GradientMatchesFiniteDifference) {
  const double h = 0.02;
  const auto k = WendlandKernel::make(3, h);
  const auto c = CubicSplineKernel::make(3, h);
  for (double q : {0.3, 0.9, 1.1, 1.7}) {
    const double r = q * h, e = 1e-4 * h;
    const double dw = (double(k.w(float(r + e))) - double(k.w(float(r - e)))) / (2 * e);
    EXPECT_NEAR(double(k.grad_factor(float(r))) * r, dw, 2e-3 * std::fabs(dw)) << "Wendland q " << q;
    const double dc = (double(c.w(float(r + e))) - double(c.w(float(r - e)))) / (2 * e);
    EXPECT_NEAR(double(c.grad_factor(float(r))) * r, dc, 2e-3 * std::fabs(dc)) << "cubic q " << q;
  }
}
