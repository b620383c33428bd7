#include "froude/towtank/savitsky.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace froude {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

// Bisection for a sign change of f on [lo, hi] (f(lo) and f(hi) of opposite signs).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, std::fabs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm > 0) == (flo > 0)) { lo = mid; flo = fm; } else { hi = mid; }
  }
  return 0.5 * (lo + hi);
}

// Lift: C_Lbeta = C_L0 - 0.0065 beta C_L0^0.6, C_L0 = tau^1.1 (0.012 lambda^0.5 + 0.0055 lambda^2.5 / Cv^2)
// (tau and beta in degrees): lambda for a trim, given the load coefficient C_Lbeta.
double wetted_lambda(double tau_deg, double beta_deg, double cv, double clb) {
  const double cl0 = bisect([&](double c) { return c - 0.0065 * beta_deg * std::pow(c, 0.6) - clb; }, 1e-9, 10.0);
  return bisect([&](double l) { return std::pow(tau_deg, 1.1) * (0.012 * std::sqrt(l) + 0.0055 * std::pow(l, 2.5) / (cv * cv)) - cl0; },
                1e-6, 100.0);
}

struct Balance {
  double moment = 0, lambda = 0, friction = 0, resistance = 0;
};

Balance balance(const SavitskyInput& in, double V, double tau_deg) {
  const double b = in.beam, beta = rad(in.deadrise_deg), tau = rad(tau_deg), eps = rad(in.thrust_angle_deg);
  const double weight = in.mass * in.g, cv = V / std::sqrt(in.g * b);
  const double clb = weight / (0.5 * in.rho * V * V * b * b);
  Balance r;
  r.lambda = wetted_lambda(tau_deg, in.deadrise_deg, cv, clb);
  const double lam = r.lambda;
  const double lp = lam * b * (0.75 - 1.0 / (5.21 * cv * cv / (lam * lam) + 2.39)); // centre of pressure
  const double c = in.lcg - lp, a = in.vcg - 0.25 * b * std::tan(beta);
  if (in.variant == SavitskyVariant::long_form) {
    const double k = 0.012 * std::sqrt(lam) * std::pow(tau_deg, 1.1);
    const double vm = V * std::sqrt(1 - (k - 0.0065 * in.deadrise_deg * std::pow(k, 0.6)) / (lam * std::cos(tau)));
    const double re = vm * lam * b / in.nu;
    const double cf = 0.075 / std::pow(std::log10(re) - 2, 2) + 0.0004;
    r.friction = in.rho * vm * vm * lam * b * b * cf / (2 * std::cos(beta));
    r.moment = weight * ((1 - std::sin(tau) * std::sin(tau + eps)) * c / std::cos(tau) - in.thrust_offset * std::sin(tau)) +
               r.friction * (a - in.thrust_offset);
    r.resistance = weight * std::tan(tau) + r.friction / std::cos(tau);
  } else {
    const double re = V * lam * b / in.nu;
    const double cf = 0.075 / std::pow(std::log10(re) - 2, 2);
    r.friction = 0.5 * in.rho * V * V * cf * lam * b * b / std::cos(beta);
    // Full balance: vertical and horizontal forces give the bottom normal force N and thrust T.
    const double n = (weight * std::cos(tau + eps) - r.friction * std::sin(eps)) / std::cos(eps);
    const double t = (r.friction * std::cos(tau) + n * std::sin(tau)) / std::cos(tau + eps);
    r.moment = n * c + r.friction * a - t * in.thrust_offset;
    r.resistance = n * std::sin(tau) + r.friction * std::cos(tau);
  }
  return r;
}

// Whisker spray (Savitsky, DeLorme and Datla 2007), drag only.
double spray_drag(const SavitskyInput& in, double V, double tau_deg) {
  const double b = in.beam, beta = rad(in.deadrise_deg), tau = rad(tau_deg);
  const double alpha = std::atan(kPi * std::tan(tau) / (2 * std::tan(beta)));
  const double theta = 2 * alpha / std::cos(beta);
  const double dlam = std::cos(theta) / (4 * std::sin(2 * alpha) * std::cos(beta));
  const double lws = b / (4 * std::sin(2 * alpha) * std::cos(beta));
  const double re = V * lws / in.nu;
  const double cf = re < 1.5e6 ? 1.328 / std::sqrt(re) : 0.074 * std::pow(re, -0.2) - 4800 / re;
  return 0.5 * in.rho * V * V * dlam * b * b * cf;
}

} // namespace

SavitskyPoint savitsky(const SavitskyInput& in, double V) {
  if (!(in.beam > 0) || !(in.mass > 0) || !(V > 0) || !(in.rho > 0) || !(in.nu > 0) || !(in.g > 0))
    throw std::invalid_argument("beam, mass, speed, rho, nu and g must be positive");
  if (!(in.deadrise_deg > 0 && in.deadrise_deg < 60)) throw std::invalid_argument("deadrise must be in (0, 60) degrees");
  SavitskyPoint p;
  p.speed = V;
  p.cv = V / std::sqrt(in.g * in.beam);
  // The equilibrium trim: the first sign change of the moment from 0.1 degrees up, then bisection.
  const auto moment = [&](double t) { return balance(in, V, t).moment; };
  double lo = 0.1, mlo = moment(lo), tau = std::numeric_limits<double>::quiet_NaN();
  for (double hi = 0.2; hi <= 30.0 + 1e-9; hi += 0.1) {
    const double mhi = moment(hi);
    if ((mlo > 0) != (mhi > 0)) { tau = bisect(moment, lo, hi); break; }
    lo = hi;
    mlo = mhi;
  }
  if (std::isnan(tau)) {
    p.trim_deg = tau;
    p.warning = "no equilibrium trim between 0.1 and 30 deg";
    return p;
  }
  const Balance r = balance(in, V, tau);
  p.trim_deg = tau;
  p.lambda = r.lambda;
  p.friction = r.friction;
  p.resistance = r.resistance;
  // lambda = (L_K + L_C) / (2 b), L_K - L_C = b tan(beta) / (pi tan(tau)).
  const double diff = in.beam * std::tan(rad(in.deadrise_deg)) / (kPi * std::tan(rad(tau)));
  p.keel_length = r.lambda * in.beam + 0.5 * diff;
  p.chine_length = r.lambda * in.beam - 0.5 * diff;
  p.sinkage = p.keel_length * std::sin(rad(tau));
  if (in.spray) p.spray = spray_drag(in, V, tau);
  std::string w;
  if (tau < 2 || tau > 15) w += "trim outside 2-15 deg; ";
  if (r.lambda > 4) w += "lambda above 4; ";
  if (p.cv < 0.6 || p.cv > 13) w += "Cv outside 0.6-13; ";
  if (p.chine_length < 0) w += "chines dry (L_C < 0); ";
  if (!w.empty()) w.resize(w.size() - 2);
  p.warning = w;
  return p;
}

} // namespace froude
