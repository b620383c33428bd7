#include "froude/towtank/tow_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace froude {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double s = 0;
  for (std::size_t i = a; i < b; ++i) s += v[i];
  return b > a ? s / double(b - a) : kNaN;
}

} // namespace

double dominant_period(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n_in = std::min(t.size(), v.size());
  if (n_in < 8 || !(t[n_in - 1] > t[0])) return kNaN;
  // Uniform resampling (linear), at most 4096 points: the periodogram is a plain DFT.
  const std::size_t n = std::min<std::size_t>(4096, n_in);
  const double span = t[n_in - 1] - t[0], dt = span / double(n - 1);
  std::vector<double> u(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = t[0] + dt * double(i);
    while (k + 2 < n_in && t[k + 1] < ti) ++k;
    const double f = t[k + 1] > t[k] ? std::clamp((ti - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0) : 0.0;
    u[i] = v[k] + f * (v[k + 1] - v[k]);
  }
  const double m = mean_of(u, 0, n);
  for (double& x : u) x -= m;
  // Frequencies j / span for j >= 2 (at least two cycles in the window) up to Nyquist.
  double best = 0, best_f = kNaN;
  for (std::size_t j = 2; j <= n / 2; ++j) {
    double re = 0, im = 0;
    const double w = 2 * M_PI * double(j) / double(n);
    for (std::size_t i = 0; i < n; ++i) {
      re += u[i] * std::cos(w * double(i));
      im -= u[i] * std::sin(w * double(i));
    }
    const double power = re * re + im * im;
    if (power > best) { best = power; best_f = double(j) / (dt * double(n)); }
  }
  return best > 0 ? 1.0 / best_f : kNaN;
}

WindowStats window_stats(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  WindowStats s;
  std::vector<double> wt, wv;
  for (std::size_t i = 0; i < std::min(t.size(), v.size()); ++i)
    if (t[i] >= t0 - 1e-12 && t[i] <= t1 + 1e-12) { wt.push_back(t[i]); wv.push_back(v[i]); }
  s.samples = wv.size();
  if (wv.empty()) {
    s.mean = s.std = s.first_half_mean = s.second_half_mean = s.drift = s.period = kNaN;
    return s;
  }
  const std::size_t n = wv.size();
  s.mean = mean_of(wv, 0, n);
  double ss = 0;
  for (double x : wv) ss += (x - s.mean) * (x - s.mean);
  s.std = n > 1 ? std::sqrt(ss / double(n - 1)) : 0.0;
  s.first_half_mean = mean_of(wv, 0, n / 2);
  s.second_half_mean = mean_of(wv, n / 2, n);
  s.drift = n >= 2 && s.mean != 0 ? (s.second_half_mean - s.first_half_mean) / std::fabs(s.mean) : kNaN;
  s.period = dominant_period(wt, wv);
  return s;
}

double settling_time(const std::vector<double>& t, const std::vector<double>& v, double reference, double band) {
  const std::size_t n = std::min(t.size(), v.size());
  if (n == 0) return kNaN;
  double settled = t.front(), block_start = t.front(), sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (i == n || t[i] >= block_start + kSettleBlock) {
      const bool in_band = count == 0 || std::fabs(sum / double(count) - reference) <= band;
      if (!in_band) settled = i < n ? t[i] : t[n - 1]; // this block is out: settled from the next one at best
      if (i == n) break;
      block_start = t[i];
      sum = 0;
      count = 0;
    }
    sum += v[i];
    ++count;
  }
  return settled;
}

const char* convergence_name(ConvergenceKind k) {
  switch (k) {
  case ConvergenceKind::monotonic: return "monotonic";
  case ConvergenceKind::oscillatory: return "oscillatory";
  case ConvergenceKind::divergent: return "divergent";
  case ConvergenceKind::unknown: return "unknown";
  }
  return "unknown";
}

GridConvergence grid_convergence(double s1, double s2, double s3, double dp1, double dp2, double dp3, double p_th) {
  GridConvergence g;
  g.s1 = s1; g.s2 = s2; g.s3 = s3;
  g.r21 = dp2 / dp1;
  g.r32 = dp3 / dp2;
  g.eps21 = s2 - s1;
  g.eps32 = s3 - s2;
  g.order = g.correction = g.delta_re = g.uncertainty = g.extrapolated = g.gci_fine = kNaN;
  if (g.eps32 == 0) {
    g.ratio = kNaN;
    g.kind = g.eps21 == 0 ? ConvergenceKind::monotonic : ConvergenceKind::divergent;
    if (g.eps21 == 0) { g.order = p_th; g.delta_re = 0; g.uncertainty = 0; g.extrapolated = s1; g.gci_fine = 0; g.correction = 1; }
    return g;
  }
  g.ratio = g.eps21 / g.eps32;
  if (g.ratio < 0) {
    g.kind = ConvergenceKind::oscillatory;
    // Oscillatory convergence: half the range of the solutions (ITTC 7.5-03-01-01).
    g.uncertainty = 0.5 * (std::max({s1, s2, s3}) - std::min({s1, s2, s3}));
    return g;
  }
  if (g.ratio >= 1) {
    g.kind = ConvergenceKind::divergent;
    return g;
  }
  g.kind = ConvergenceKind::monotonic;
  // Observed order; with unequal ratios the fixed-point form of Celik et al. (2008):
  // p = ln(eps32 / eps21) + ln((r21^p - 1) / (r32^p - 1)), divided by ln r21.
  const double a = std::log(g.eps32 / g.eps21);
  double p = a / std::log(g.r21);
  for (int it = 0; it < 200 && std::fabs(g.r21 - g.r32) > 1e-12; ++it) {
    const double q = std::log((std::pow(g.r21, p) - 1) / (std::pow(g.r32, p) - 1));
    const double next = (a + q) / std::log(g.r21);
    if (!std::isfinite(next)) break;
    if (std::fabs(next - p) < 1e-14) { p = next; break; }
    p = next;
  }
  g.order = p;
  const double rp = std::pow(g.r21, p);
  g.delta_re = g.eps21 / (rp - 1);
  g.extrapolated = s1 - g.delta_re;
  g.correction = (rp - 1) / (std::pow(g.r21, p_th) - 1);
  const double one_c = std::fabs(1 - g.correction);
  g.uncertainty = (one_c < 0.125 ? 9.6 * one_c * one_c + 1.1 : 2 * one_c + 1) * std::fabs(g.delta_re);
  g.gci_fine = s1 != 0 ? 1.25 * std::fabs(g.eps21 / s1) / (rp - 1) : kNaN;
  return g;
}

} // namespace froude
