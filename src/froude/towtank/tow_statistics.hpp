#pragma once
// Statistics of a tow run's time series over the averaging window: mean, standard deviation, the
// drift of the mean between the window's two halves and the dominant period of oscillation; and
// the grid convergence of a result over three resolutions (ITTC 7.5-03-01-01 with the
// correction-factor uncertainty of Stern et al. 2001, and Roache's grid convergence index).
#include <string>
#include <vector>

namespace froude {

struct WindowStats {
  std::size_t samples = 0;
  double mean = 0, std = 0;
  double first_half_mean = 0, second_half_mean = 0;
  double drift = 0;     // (second half mean - first half mean) / |mean|
  double period = 0;    // s: the strongest oscillation's period (periodogram peak); NaN if none
};

// A run is steady when the mean resistance of the window's two halves differ by at most 2 % of the
// window's mean.
constexpr double kSteadyDrift = 0.02;
inline bool is_steady(const WindowStats& s) { return s.drift == s.drift && (s.drift < 0 ? -s.drift : s.drift) <= kSteadyDrift; }

// When a series has settled: its block means (kSettleBlock s each, from the start) compared with
// `reference` (the window's second-half mean); the start of the first block from which every
// later block lies within `band` of it. The series' last time when even the last block is out
// (still moving at the end), its first when every block is in.
constexpr double kSettleBlock = 0.25;
double settling_time(const std::vector<double>& t, const std::vector<double>& v, double reference, double band);

// Over the samples with t0 <= t <= t1 (t sorted). NaN fields when the window is empty.
WindowStats window_stats(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1);

// The period (s) of the highest peak of the periodogram of v (mean removed), the series
// resampled uniformly; periods longer than half the span are not resolved (NaN if none).
double dominant_period(const std::vector<double>& t, const std::vector<double>& v);

enum class ConvergenceKind { monotonic, oscillatory, divergent, unknown };
const char* convergence_name(ConvergenceKind k);

struct GridConvergence {
  ConvergenceKind kind = ConvergenceKind::unknown;
  double s1 = 0, s2 = 0, s3 = 0;      // fine, medium, coarse solutions
  double r21 = 0, r32 = 0;            // refinement ratios dp2 / dp1, dp3 / dp2
  double eps21 = 0, eps32 = 0;        // S2 - S1, S3 - S2
  double ratio = 0;                   // R_G = eps21 / eps32
  double order = 0;                   // p_G, observed (NaN unless monotonic)
  double correction = 0;              // C_G = (r^p_G - 1) / (r^p_th - 1)
  double delta_re = 0;                // Richardson error estimate of the fine solution, eps21 / (r21^p_G - 1)
  double uncertainty = 0;             // U_G (absolute)
  double extrapolated = 0;            // S1 - delta_re
  double gci_fine = 0;                // Roache's GCI of the fine grid, relative (1.25 |eps21 / S1| / (r21^p - 1))
};

// s1 at dp1 (finest) .. s3 at dp3 (coarsest); p_theory is the scheme's formal order (2).
GridConvergence grid_convergence(double s1, double s2, double s3, double dp1, double dp2, double dp3,
                                 double p_theory = 2.0);

} // namespace froude
