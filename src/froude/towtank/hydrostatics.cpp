#include "froude/towtank/hydrostatics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/geometry/mesh_clip.hpp"
#include "froude/io/input_error.hpp"

namespace froude {
namespace {

// Waterplane of a hull trimmed by `trim`: world up and world forward in the hull frame.
struct Attitude {
  double up[3], forward[3];
  explicit Attitude(double trim)
      : up{std::sin(trim), 0, std::cos(trim)}, forward{std::cos(trim), 0, -std::sin(trim)} {}
};

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Floating {
  double height = 0; // plane offset d along `up`
  ClippedSolid clipped;
};

// The waterplane height at which the displaced volume is `volume`, for one trim: the volume
// grows monotonically with the height, so bisection to the last bit.
Floating float_at_trim(const TriangleMesh& m, const Attitude& at, double volume) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& v : m.vertices) {
    lo = std::min(lo, dot(v.data(), at.up));
    hi = std::max(hi, dot(v.data(), at.up));
  }
  Floating f;
  Plane p;
  for (int a = 0; a < 3; ++a) p.n[a] = at.up[a];
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::fabs(hi)); ++it) {
    p.d = 0.5 * (lo + hi);
    const double v = clip_below(m, p, at.forward).volume;
    (v < volume ? lo : hi) = p.d;
  }
  p.d = 0.5 * (lo + hi);
  f.height = p.d;
  f.clipped = clip_below(m, p, at.forward);
  return f;
}

// Horizontal (world forward) distance from G to B: zero at equilibrium.
double lever(const Floating& f, const Attitude& at, const double* cog) {
  const double bg[3] = {f.clipped.centroid[0] - cog[0], f.clipped.centroid[1] - cog[1], f.clipped.centroid[2] - cog[2]};
  return dot(bg, at.forward);
}

} // namespace

HydrostaticsResult solve_hydrostatics(const TriangleMesh& m, const HydrostaticsInput& in, const std::string& label) {
  const MeshProperties props = mesh_properties(m);
  if (!props.oriented() || props.volume <= 0)
    throw InputError(fmt::format("{}: hydrostatics needs a closed mesh with outward normals (see 'froude mesh')", label));
  const double volume = in.mass / in.rho;
  if (!(volume > 0) || volume >= props.volume)
    throw InputError(fmt::format("{}: a mass of {} kg needs {:.6g} m^3 of water at rho = {}, but the closed hull "
                                 "displaces at most {:.6g} m^3: it sinks",
                                 label, in.mass, volume, in.rho, props.volume));
  // Trim: scan +-45 deg for a sign change of the lever nearest to level, then bisect it.
  const auto lever_at = [&](double trim) {
    const Attitude at(trim);
    return lever(float_at_trim(m, at, volume), at, in.cog);
  };
  const double deg = M_PI / 180, step = 1 * deg;
  double a = 0, fa = lever_at(0), b = 0;
  bool bracket = fa == 0;
  double prev[2] = {fa, fa}; // last lever bow up, bow down
  for (int n = 1; !bracket && n <= 45; ++n)
    for (int k = 0; k < 2 && !bracket; ++k) {
      const double sign = k == 0 ? 1.0 : -1.0, t = sign * n * step, ft = lever_at(t);
      if ((ft <= 0) != (prev[k] <= 0)) {
        a = sign * (n - 1) * step;
        fa = prev[k];
        b = t;
        bracket = true;
      }
      prev[k] = ft;
    }
  if (!bracket)
    throw InputError(fmt::format("{}: no trim within +-45 deg puts the centre of buoyancy under the centre of gravity "
                                 "(x = {} m); check --cog", label, in.cog[0]));
  for (int it = 0; it < 200 && fa != 0 && std::fabs(b - a) > 1e-14; ++it) {
    const double c = 0.5 * (a + b), fc = lever_at(c);
    if ((fc <= 0) == (fa <= 0)) { a = c; fa = fc; } else { b = c; }
  }
  const double trim = fa == 0 ? a : 0.5 * (a + b);
  const Attitude at(trim);
  const Floating f = float_at_trim(m, at, volume);
  HydrostaticsResult r;
  r.trim = trim;
  r.waterplane_height = f.height;
  double low = std::numeric_limits<double>::max();
  for (const auto& v : m.vertices) low = std::min(low, dot(v.data(), at.up));
  r.draft = f.height - low;
  r.displaced_volume = f.clipped.volume;
  for (int i = 0; i < 3; ++i) {
    r.centre_of_buoyancy[i] = f.clipped.centroid[i];
    r.centre_of_flotation[i] = f.clipped.section.centroid[i];
    r.plane_normal[i] = at.up[i];
  }
  r.waterplane_area = f.clipped.section.area;
  r.wetted_surface = f.clipped.surface_area;
  // Metacentric radii: waterplane second moments about its centroidal axes over the volume; GM =
  // BM - BG with BG the height of G above B along the vertical.
  r.bm_transverse = f.clipped.section.i_vv / volume;
  r.bm_longitudinal = f.clipped.section.i_uu / volume;
  const double bg[3] = {in.cog[0] - r.centre_of_buoyancy[0], in.cog[1] - r.centre_of_buoyancy[1],
                        in.cog[2] - r.centre_of_buoyancy[2]};
  const double bg_up = dot(bg, at.up);
  r.gm_transverse = r.bm_transverse - bg_up;
  r.gm_longitudinal = r.bm_longitudinal - bg_up;
  return r;
}

} // namespace froude
