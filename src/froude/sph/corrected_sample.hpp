#pragma once
// The first-order corrected interpolation of Liu and Liu (2006) of several fields at a point that
// is not a particle (an open boundary's ghost node), summed neighbour by neighbour:
//   [sum W V      sum r W V    ] [f    ]   [sum f W V  ]
//   [sum dW V     sum r (x) dW V] [grad f] = [sum f dW V ]
// over the fluid particles j around the point (r = x_j - x, dW = grad W, V = m / rho_j); Shepard's
// value without a gradient where the matrix is ill-conditioned (|det| below a threshold: few or
// one-sided neighbours). FROUDE_HD, in double: the host's open boundaries and the device's add the
// same terms in the same form.
#include <cmath>

#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/host_device.hpp"

namespace froude::sph {

// The fields interpolated: velocity x, y, z and density.
constexpr int kSampleFields = 4;

struct CorrectedSample {
  double value[kSampleFields] = {0, 0, 0, 0};
  double gradient[kSampleFields][3] = {}; // world axes; zero when not first order
  bool first_order = false;
  int neighbours = 0;
  double kernel_sum = 0; // sum W V over the fluid: about 1 where the support is full of fluid
  // The value extrapolated from the ghost node to point p: value + (p - ghost) . gradient.
  FROUDE_HD double at(int field, const double ghost[3], const double p[3]) const {
    return value[field] + gradient[field][0] * (p[0] - ghost[0]) + gradient[field][1] * (p[1] - ghost[1]) +
           gradient[field][2] * (p[2] - ghost[2]);
  }
};

class CorrectedSums {
public:
  FROUDE_HD explicit CorrectedSums(int dim) : dim_(dim), axes_{0, dim == 3 ? 1 : 2, 2} {}

  // One neighbour: r from the point to it, w = W V, fgrad = (|grad W| / r) V, f its fields (its
  // image's velocity signs applied).
  FROUDE_HD void add(const double r[3], double w, double fgrad, const double f[kSampleFields]) {
    a_[0][0] += w;
    for (int p = 0; p < dim_; ++p) {
      const double rp = r[axes_[p]];
      a_[0][1 + p] += rp * w;
      a_[1 + p][0] += fgrad * rp;
      for (int q = 0; q < dim_; ++q) a_[1 + p][1 + q] += r[axes_[q]] * fgrad * rp;
    }
    for (int q = 0; q < kSampleFields; ++q) {
      b_[q][0] += f[q] * w;
      for (int p = 0; p < dim_; ++p) b_[q][1 + p] += f[q] * fgrad * r[axes_[p]];
      shepard_[q] += f[q] * w;
    }
    wsum_ += w;
    ++neighbours_;
  }

  // Moments summed elsewhere (the host's lanes over many neighbours): a and b as add() forms
  // them, over `count` neighbours.
  FROUDE_HD void add_moments(const double a[4][4], const double b[kSampleFields][4], int count) {
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q) a_[p][q] += a[p][q];
    for (int q = 0; q < kSampleFields; ++q) {
      for (int p = 0; p < 4; ++p) b_[q][p] += b[q][p];
      shepard_[q] += b[q][0];
    }
    wsum_ += a[0][0];
    neighbours_ += count;
  }

  // The sample (solves in place: call once). neighbours = 0 and zeros where none was added.
  FROUDE_HD CorrectedSample solve(double det_threshold) {
    CorrectedSample out;
    out.neighbours = neighbours_;
    if (neighbours_ == 0) return out;
    out.kernel_sum = wsum_;
    const double det = neighbours_ > dim_ ? solve_small<4, kSampleFields>(a_, b_, dim_ + 1) : 0.0;
    out.first_order = std::fabs(det) >= det_threshold;
    for (int q = 0; q < kSampleFields; ++q) {
      if (out.first_order) {
        out.value[q] = b_[q][0];
        for (int p = 0; p < dim_; ++p) out.gradient[q][axes_[p]] = b_[q][1 + p];
      } else {
        out.value[q] = shepard_[q] / wsum_;
      }
    }
    return out;
  }

private:
  int dim_;
  int axes_[3]; // the dim axes in use
  double a_[4][4] = {}, b_[kSampleFields][4] = {};
  double shepard_[kSampleFields] = {}, wsum_ = 0;
  int neighbours_ = 0;
};

} // namespace froude::sph
