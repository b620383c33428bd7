#include "froude/towtank/tow_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "froude/io/atomic_file.hpp"
#include "froude/io/vtp_reader.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/neighbours/near_point.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/solver/body_loads.hpp"
#include "froude/sph/kernels.hpp"
#include "froude/sph/mdbc_terms.hpp"
#include "froude/towtank/tank_case.hpp"
#include "froude/towtank/tow_analysis.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

long bin_of(double v, double origin, double width) { return long(std::floor((v - origin) / width)); }

// The stagnation line as x = x0 + s |y| from the pressure maximum along each buttock (a strip of
// constant |y| one sample spacing wide between the keel and the chine): along a buttock the
// bottom pressure rises from the transom to the spray root and falls in the whisker spray ahead
// of it, so the maximum marks the stagnation point (the same locus as the transverse maxima
// between L_C and L_K, and defined on every buttock). The line starts at the keel and runs
// outboard and aft: buttocks are taken from the keel out while each maximum lies no more than
// `spacing / tan 5 deg` aft of (or 2 spacings ahead of) the previous one, so that buttocks the
// line never crosses (a hull riding on its keel, the chine dry: their maxima sit at the transom)
// do not bend it. Least squares over the buttocks taken; `reach` gets the outermost |y| taken.
bool fit_stagnation_line(const PlaningBottom& b, const BottomState& s, WettedLengths& w, double& x0, double& slope,
                         double& reach) {
  std::map<long, std::size_t> best;
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    if (!b.bottom[i] || b.keel[i] || b.chine[i] || s.wet[i] < 0.5) continue;
    const double y = std::fabs(b.samples[i].p[1]);
    if (y >= b.half_beam - b.spacing) continue;
    const long k = bin_of(y, 0, b.spacing);
    auto it = best.find(k);
    if (it == best.end() || s.pressure[i] > s.pressure[it->second]) best[k] = i;
  }
  const double max_aft = b.spacing / std::tan(5 * kDeg), max_ahead = 2 * b.spacing;
  double sy = 0, sx = 0, syy = 0, sxy = 0, prev = 0;
  long last = -1;
  std::size_t n = 0;
  reach = 0;
  for (const auto& [k, i] : best) {
    const double x = b.samples[i].p[0], y = std::fabs(b.samples[i].p[1]);
    if (n > 0 && (k > last + 2 || x < prev - max_aft - b.spacing * double(k - last - 1) / std::tan(5 * kDeg) ||
                  x > prev + max_ahead))
      break; // the line has left the wetted bottom (or a gap of dry buttocks)
    w.stagnation_points.push_back({x, y});
    sy += y; sx += x; syy += y * y; sxy += x * y;
    prev = x;
    last = k;
    reach = y;
    ++n;
  }
  const double dn = double(n);
  if (n < 3 || !(dn * syy - sy * sy > 0)) return false;
  slope = (dn * sxy - sx * sy) / (dn * syy - sy * sy);
  x0 = (sx - slope * sy) / dn;
  return true;
}

struct Pose {
  double x[3] = {0, 0, 0};
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

// The body's pose at time t from bodies/hull.csv (the nearest row; rows are 5 ms apart or finer):
// R = Rz(yaw) Ry(pitch) Rx(roll).
Pose pose_at(const CsvTable& b, const std::string& file, double t) {
  const auto& ts = b.column("time_s", file);
  std::size_t k = std::size_t(std::lower_bound(ts.begin(), ts.end(), t) - ts.begin());
  if (k == ts.size() || (k > 0 && std::fabs(ts[k - 1] - t) < std::fabs(ts[k] - t))) k = k > 0 ? k - 1 : 0;
  Pose p;
  p.x[0] = b.column("x_m", file)[k]; p.x[1] = b.column("y_m", file)[k]; p.x[2] = b.column("z_m", file)[k];
  const double r = b.column("roll_deg", file)[k] * kDeg, q = b.column("pitch_deg", file)[k] * kDeg,
               y = b.column("yaw_deg", file)[k] * kDeg;
  const double cr = std::cos(r), sr = std::sin(r), cq = std::cos(q), sq = std::sin(q), cy = std::cos(y), sy = std::sin(y);
  const double M[3][3] = {{cy * cq, cy * sq * sr - sy * cr, cy * sq * cr + sy * sr},
                          {sy * cq, sy * sq * sr + cy * cr, sy * sq * cr - cy * sr},
                          {-sq, cq * sr, cq * cr}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.R[i][j] = M[i][j];
  return p;
}

// The snapshots listed in a run's particles.pvd: (time, file). Of a refined run's levels, written as
// the parts of one entry, the finest (the hull's, whose box holds the flow round it).
std::vector<std::pair<double, std::string>> snapshot_list(const std::string& pvd) {
  std::vector<std::pair<double, std::string>> out;
  std::vector<long> parts;
  std::ifstream in(pvd);
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find("timestep=\""), f = line.find("file=\""), p = line.find("part=\"");
    if (t == std::string::npos || f == std::string::npos) continue;
    const double time = std::strtod(line.c_str() + t + 10, nullptr);
    const long part = p == std::string::npos ? 0 : std::strtol(line.c_str() + p + 6, nullptr, 10);
    const auto e = line.find('"', f + 6);
    std::string file = line.substr(f + 6, e - f - 6);
    if (!out.empty() && out.back().first == time) {
      if (part > parts.back()) { out.back().second = std::move(file); parts.back() = part; }
      continue;
    }
    out.emplace_back(time, std::move(file));
    parts.push_back(part);
  }
  return out;
}

// The fluid of one snapshot, sorted by cell for neighbour queries.
struct FluidCloud {
  std::vector<double> x, y, z;
  std::vector<float> vx, vy, vz, p, rho;
  std::vector<std::uint8_t> surface;
  CellGrid grid;
  CellRanges cells;
};

// Whether a snapshot already holds the mirror images (output.mirror): some particle lies beyond
// a mirror plane of the run's domain.
bool holds_images(const Domain& d, const std::vector<double>& pos, const std::vector<std::size_t>& keep) {
  for (std::size_t i : keep)
    for (int a = 0; a < 3; ++a) {
      const double x = pos[3 * i + std::size_t(a)];
      if ((d.mirror_lo[a] && x < d.lo[a] - CellImage::kOnPlane) || (d.mirror_hi[a] && x > d.hi[a] + CellImage::kOnPlane))
        return true;
    }
  return false;
}

// The fluid of a snapshot, sorted into cells of at least `cell`: the whole problem, so a snapshot
// of a half tank written without its mirror images (tank.mirror_output: false) gets them here,
// as the run writes them, and the analysis reads the same either way.
FluidCloud load_fluid(const std::string& file, double cell, const Domain& domain) {
  const io::VtpData d = io::read_vtp(file);
  const auto& pos = d.at("position", file).values;
  const auto& type = d.at("type", file).values;
  const auto& vel = d.at("velocity", file).values;
  const auto& pr = d.at("pressure", file).values;
  const auto& rho = d.at("density", file).values;
  const auto& ids = d.at("id", file).values;
  const auto fs_it = d.arrays.find("free_surface");
  FluidCloud f;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < d.points; ++i)
    if (type[i] == 0) keep.push_back(i); // fluid only (walls, hull and buffers are not water)
  if (keep.empty()) return f;
  // Each kept particle and its images: (source index, image number).
  std::vector<std::pair<std::size_t, std::size_t>> parts;
  const std::size_t copies = holds_images(domain, pos, keep) ? 1 : std::size_t(1) << domain.mirror_count();
  std::vector<double> x, y, z;
  std::vector<float> v;
  std::vector<std::uint32_t> id;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t m = 0; m < copies; ++m)
    for (std::size_t i : keep) {
      double q[3] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
      float u[3] = {float(vel[3 * i]), float(vel[3 * i + 1]), float(vel[3 * i + 2])};
      if (m != 0 && !domain.mirror_image(m, q, u, 0.5 * CellImage::kOnPlane)) continue;
      parts.emplace_back(i, m);
      x.push_back(q[0]); y.push_back(q[1]); z.push_back(q[2]);
      v.insert(v.end(), u, u + 3);
      id.push_back(std::uint32_t(ids[i]));
      for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], q[a]); hi[a] = std::max(hi[a], q[a]); }
    }
  for (int a = 0; a < 3; ++a) { lo[a] -= cell; hi[a] += cell; }
  f.grid = CellGrid::make(3, lo, hi, cell);
  // Cells in id order (an image after its particle): the same sums whether the snapshot is one
  // file or a partitioned run's pieces.
  CellSorter sorter;
  sorter.sort(f.grid, x.data(), y.data(), z.data(), x.size(), nullptr, f.cells, id.data());
  for (std::uint32_t k : sorter.permutation()) {
    const std::size_t i = parts[k].first;
    f.x.push_back(x[k]); f.y.push_back(y[k]); f.z.push_back(z[k]);
    f.vx.push_back(v[3 * k]); f.vy.push_back(v[3 * k + 1]); f.vz.push_back(v[3 * k + 2]);
    f.p.push_back(float(pr[i])); f.rho.push_back(float(rho[i]));
    f.surface.push_back(fs_it != d.arrays.end() ? std::uint8_t(fs_it->second.values[i]) : 0);
  }
  return f;
}

template <class F>
void for_fluid_near(const FluidCloud& f, const double p[3], double radius, F&& visit) {
  if (f.x.empty()) return;
  for_each_near_point(f.grid, f.cells.begin.data(), 0, f.x.data(), f.y.data(), f.z.data(), p, radius,
                      [&](std::size_t j, const double*, double r2, const CellImage&) { visit(j, std::sqrt(r2)); });
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"); }

} // namespace

PlaningBottom planing_bottom(const TriangleMesh& hull, double half_beam, double spacing) {
  PlaningBottom b;
  b.samples = mesh_samples(hull, spacing);
  b.half_beam = half_beam;
  b.spacing = spacing;
  b.transom_x = std::numeric_limits<double>::max();
  for (const auto& v : hull.vertices) b.transom_x = std::min(b.transom_x, v[0]);
  const std::size_t n = b.samples.size();
  b.bottom.assign(n, false);
  b.keel.assign(n, false);
  b.chine.assign(n, false);
  std::map<long, double> widest; // per section: the bottom's largest |y|
  for (std::size_t i = 0; i < n; ++i) {
    b.bottom[i] = b.samples[i].n[2] < -0.5;
    if (!b.bottom[i]) continue;
    const long k = bin_of(b.samples[i].p[0], b.transom_x, spacing);
    widest[k] = std::max(widest[k], std::fabs(b.samples[i].p[1]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!b.bottom[i]) continue;
    const double y = std::fabs(b.samples[i].p[1]);
    b.keel[i] = y <= spacing;
    b.chine[i] = !b.keel[i] && y >= widest[bin_of(b.samples[i].p[0], b.transom_x, spacing)] - spacing;
  }
  return b;
}

WettedLengths wetted_lengths(const PlaningBottom& b, const BottomState& s) {
  WettedLengths w;
  double keel = -1, chine = -1;
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    if (s.wet[i] < 0.5) continue;
    const double x = b.samples[i].p[0] - b.transom_x;
    if (b.keel[i]) keel = std::max(keel, x);
    if (b.chine[i]) chine = std::max(chine, x);
  }
  // Savitsky's wetted lengths end at the spray root: where the stagnation line meets the keel and
  // the chine (the whisker spray ahead of it wets the bottom but carries no planing lift). Without a
  // line, the wetted extents along the keel and the chine.
  w.keel = std::max(keel, 0.0);
  double x0 = 0, slope = 0, reach = 0;
  if (fit_stagnation_line(b, s, w, x0, slope, reach)) {
    w.stagnation_keel_x = x0 - b.transom_x;
    w.stagnation_chine_x = x0 + slope * b.half_beam - b.transom_x;
    w.stagnation_angle_deg = std::atan2(1.0, std::fabs(slope)) / kDeg; // the line's angle to the keel
    w.stagnation_slope = slope;
    w.stagnation_reach = reach;
    w.keel = std::clamp(w.stagnation_keel_x, 0.0, w.keel);
    // The line reaches the chine only if its buttocks do; otherwise the chine's own wetted extent.
    const bool to_chine = reach >= b.half_beam - 3 * b.spacing;
    w.chine = to_chine ? std::clamp(w.stagnation_chine_x, 0.0, w.keel) : std::clamp(chine, 0.0, w.keel);
    if (!to_chine) w.stagnation_chine_x = kNaN;
    for (std::size_t i = 0; i < b.samples.size(); ++i) {
      const double ay = std::fabs(b.samples[i].p[1]);
      if (b.bottom[i] && s.wet[i] >= 0.5 && ay <= reach + b.spacing && b.samples[i].p[0] > x0 + slope * ay + b.spacing)
        w.whisker_area += b.samples[i].area;
    }
  } else {
    // No line (a hull barely wetted, or too few buttocks): the chine's forward-most wetted point.
    w.stagnation_angle_deg = w.stagnation_keel_x = w.stagnation_chine_x = kNaN;
    w.chine = std::max(chine, 0.0);
  }
  w.lambda = b.half_beam > 0 ? (w.keel + w.chine) / (4 * b.half_beam) : kNaN;
  return w;
}

SurfaceResult analyse_surface(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                              const std::string& dir, double trim_deg) {
  SurfaceResult r;
  // The run's own physics and mirror planes (its generated case): kernel, h, particle mass, rho0, g.
  CaseConfig frame = run_case_frame(dir);
  frame.dp = frame.finest_dp(); // a refined run's snapshots are read on its finest level
  const PhysicsParams prm = derive_physics(frame, tank.depth);
  const Domain domain = frame.domain.value_or(Domain{});
  const double dp = run.dp, support = prm.support(), rho0 = prm.eos.rho0, m = prm.mass_fluid;
  const double half_beam = 0.5 * hull.savitsky_beam;
  // Savitsky's relations at the measured trim (Savitsky 1964, eqs. 3 and 6 there).
  const double tau = trim_deg * kDeg, beta = hull.deadrise;
  r.savitsky_lk_minus_lc = tau > 0 ? 2 * half_beam * std::tan(beta) / (M_PI * std::tan(tau)) : kNaN;
  r.savitsky_stagnation_angle_deg = tau > 0 ? std::atan(M_PI * std::tan(tau) / (2 * std::tan(beta))) / kDeg : kNaN;
  const std::string pvd = (fs::path(dir) / "snapshots" / "particles.pvd").string();
  std::vector<std::pair<double, std::string>> snaps;
  const auto [t0, t1] = averaging_window(c, run);
  for (const auto& [t, f] : snapshot_list(pvd))
    if (t >= t0 - 1e-9 && t <= t1 + 1e-9) snaps.emplace_back(t, f);
  if (snaps.empty()) {
    r.note = "no snapshots in the averaging window (time.output_interval = 0?)";
    return r;
  }
  const PlaningBottom bottom = planing_bottom(hull.mesh, half_beam, 0.5 * dp);
  const std::size_t ns = bottom.samples.size();
  const HullPlacement pl = place_hull(c, hull, tank, run);
  const std::string bf = (fs::path(dir) / "bodies/hull.csv").string();
  const CsvTable poses = read_csv_table(bf);
  const double calm = tank.depth;
  std::vector<double> wet_sum(ns, 0), p_sum(ns, 0), pd_sum(ns, 0);
  const double g = -prm.gravity[2];
  const float gvec[3] = {prm.gravity[0], prm.gravity[1], prm.gravity[2]};
  std::vector<double> t_series, keel_s, chine_s, lambda_s, angle_s, whisker_s, mass_s, flux_s;
  std::map<long, double> edge;
  std::string spray_rows;
  for (std::size_t k = 0; k < snaps.size(); ++k) {
    const auto& [t, file] = snaps[k];
    const FluidCloud f = load_fluid((fs::path(dir) / "snapshots" / file).string(), prm.min_cell_side(), domain);
    const Pose pose = pose_at(poses, bf, t);
    // Hull samples to the world at this pose: w = X + R (place(p) - cog0).
    BottomState st{std::vector<double>(ns, 0), std::vector<double>(ns, 0)};
    std::vector<double> total(ns, 0);
    sph::with_kernel(prm.kernel, 3, prm.h, [&](const auto& kern) {
#pragma omp parallel for schedule(dynamic, 256)
      for (std::size_t i = 0; i < ns; ++i) {
        double q[3], w[3];
        pl.to_world(bottom.samples[i].p.data(), q);
        for (int a = 0; a < 3; ++a) q[a] -= pl.cog[a];
        for (int a = 0; a < 3; ++a) w[a] = pose.x[a] + pose.R[a][0] * q[0] + pose.R[a][1] * q[1] + pose.R[a][2] * q[2];
        // The footprint's criterion and surface pressure, as the run's loads read them (body_loads.hpp).
        FootprintSum sum;
        for_fluid_near(f, w, support, [&](std::size_t j, double dist) {
          const float d[3] = {float(w[0] - f.x[j]), float(w[1] - f.y[j]), float(w[2] - f.z[j])};
          sum.add(double(kern.w(float(dist))) * m / double(f.rho[j]), sph::carried_pressure(f.p[j], f.rho[j], gvec, d));
        });
        const bool wet = sum.wet();
        st.wet[i] = wet ? 1 : 0;
        total[i] = wet ? sum.pressure() : 0;
        // The hydrodynamic part (the hydrostatic head of the sample's depth below the calm water
        // removed): the stagnation line is its ridge, also where the hull's depth dominates the total.
        st.pressure[i] = wet ? total[i] - rho0 * g * (calm - w[2]) : 0;
      }
    });
    for (std::size_t i = 0; i < ns; ++i) {
      wet_sum[i] += st.wet[i];
      p_sum[i] += total[i];
      pd_sum[i] += st.pressure[i];
    }
    const WettedLengths w = wetted_lengths(bottom, st);
    // Spray: fluid a layer above the calm water alongside the hull (transom to stem), ahead of
    // the stagnation line (whisker) or outboard of the chine aft of where the line meets it (main).
    double whisker_mass = 0, main_mass = 0, flux = 0;
    const double x_line0 = std::isfinite(w.stagnation_keel_x) ? w.stagnation_keel_x : w.keel;
    const double slope = std::isfinite(w.stagnation_keel_x) ? w.stagnation_slope : 0.0;
    const double bow = hull.hi[0] - bottom.transom_x;
    const bool last = k + 1 == snaps.size();
    for (std::size_t j = 0; j < f.x.size(); ++j) {
      const double wpt[3] = {f.x[j], f.y[j], f.z[j]};
      double d[3] = {wpt[0] - pose.x[0], wpt[1] - pose.x[1], wpt[2] - pose.x[2]}, q[3], ph[3];
      for (int a = 0; a < 3; ++a) q[a] = pose.R[0][a] * d[0] + pose.R[1][a] * d[1] + pose.R[2][a] * d[2] + pl.cog[a];
      pl.to_hull(q, ph);
      const double x = ph[0] - bottom.transom_x, ay = std::fabs(ph[1]);
      // Above the calm water: a dp above the top layer's centres (dp/2 below it at rest).
      const bool above = f.z[j] > calm + 0.5 * dp, alongside = x >= 0 && x <= bow;
      int cls = 0;
      if (above && alongside) {
        const double x_line = x_line0 + slope * std::min(ay, half_beam);
        // Outboard of the chine, whisker spray only ahead of where the line meets the chine; a
        // line that never reaches the chine (chine dry) leaves all the outboard spray main spray.
        const bool chine_met = std::isfinite(w.stagnation_chine_x);
        if (ay <= half_beam ? x > x_line : chine_met && x > w.chine) cls = 1;
        else if (ay > half_beam) cls = 2;
      }
      if (cls == 1) whisker_mass += m;
      if (cls == 2) {
        main_mass += m;
        // Through the surface |y| = b/2 + dp: the slab within dp of it, outward velocity.
        if (std::fabs(ay - half_beam - dp) <= dp) {
          const double vw[3] = {f.vx[j], f.vy[j], f.vz[j]};
          double vb[3], vh[3];
          for (int a = 0; a < 3; ++a) vb[a] = pose.R[0][a] * vw[0] + pose.R[1][a] * vw[1] + pose.R[2][a] * vw[2];
          pl.to_hull(vb, vh, true);
          flux += m * vh[1] * (ph[1] >= 0 ? 1 : -1) / (2 * dp);
        }
        r.spray_height = std::max(r.spray_height, f.z[j] - calm);
        r.spray_reach = std::max(r.spray_reach, ay - half_beam);
      }
      if (cls > 0) {
        const long e = bin_of(x, 0, 2 * dp);
        edge[e] = std::max(edge[e], ay);
      }
      const bool near = x >= -0.5 * hull.loa && x <= bow + 0.5 * hull.loa && ay <= half_beam + 0.5 * hull.loa;
      if (last && near && (cls > 0 || f.surface[j]))
        spray_rows += fmt::format("{:.5g},{:.5g},{:.5g},{:.5g},{},{}\n", ph[0], ph[1], ph[2], f.z[j] - calm, cls,
                                  int(f.surface[j]));
    }
    t_series.push_back(t);
    keel_s.push_back(w.keel); chine_s.push_back(w.chine); lambda_s.push_back(w.lambda);
    angle_s.push_back(w.stagnation_angle_deg); whisker_s.push_back(w.whisker_area);
    mass_s.push_back(whisker_mass + main_mass); flux_s.push_back(flux);
    r.main_spray_mass += main_mass / double(snaps.size());
    r.whisker_spray_mass += whisker_mass / double(snaps.size());
  }
  // The window's mean bottom: wetted where wet in at least half the snapshots, mean wetted pressure.
  BottomState mean{std::vector<double>(ns), std::vector<double>(ns)};
  std::vector<double> mean_total(ns, 0);
  for (std::size_t i = 0; i < ns; ++i) {
    mean.wet[i] = wet_sum[i] / double(snaps.size());
    mean.pressure[i] = wet_sum[i] > 0 ? pd_sum[i] / wet_sum[i] : 0;
    mean_total[i] = wet_sum[i] > 0 ? p_sum[i] / wet_sum[i] : 0;
  }
  r.mean = wetted_lengths(bottom, mean);
  r.keel = window_stats(t_series, keel_s, t0, t1);
  r.chine = window_stats(t_series, chine_s, t0, t1);
  r.lambda = window_stats(t_series, lambda_s, t0, t1);
  r.stagnation_angle_deg = window_stats(t_series, angle_s, t0, t1);
  r.whisker_area = window_stats(t_series, whisker_s, t0, t1);
  r.spray_mass = window_stats(t_series, mass_s, t0, t1);
  r.spray_flux = window_stats(t_series, flux_s, t0, t1);
  for (const auto& [e, y] : edge) r.spray_edge.push_back({(double(e) + 0.5) * 2 * dp, y});
  r.available = true;
  // Files for the pictures and for anyone who wants the maps.
  std::string hs = "x_m,y_m,z_m,nx,ny,nz,area_m2,bottom,keel,chine,wet_fraction,pressure_Pa,dynamic_pressure_Pa\n";
  for (std::size_t i = 0; i < ns; ++i) {
    const MeshSample& q = bottom.samples[i];
    hs += fmt::format("{:.6g},{:.6g},{:.6g},{:.4g},{:.4g},{:.4g},{:.4g},{},{},{},{:.4g},{:.6g},{:.6g}\n", q.p[0], q.p[1],
                      q.p[2], q.n[0], q.n[1], q.n[2], q.area, int(bottom.bottom[i]), int(bottom.keel[i]),
                      int(bottom.chine[i]), mean.wet[i], mean_total[i], mean.pressure[i]);
  }
  io::write_file_atomic((fs::path(dir) / "hull_surface.csv").string(), hs);
  std::string pl_csv = "time_s,keel_wetted_length_m,chine_wetted_length_m,lambda,stagnation_angle_deg,"
                       "whisker_spray_area_m2,spray_mass_kg,spray_mass_flux_kgps\n";
  for (std::size_t k = 0; k < t_series.size(); ++k)
    pl_csv += fmt::format("{:.6g},{},{},{},{},{},{},{}\n", t_series[k], csv_number(keel_s[k]), csv_number(chine_s[k]),
                          csv_number(lambda_s[k]), csv_number(angle_s[k]), csv_number(whisker_s[k]), csv_number(mass_s[k]),
                          csv_number(flux_s[k]));
  io::write_file_atomic((fs::path(dir) / "planing.csv").string(), pl_csv);
  io::write_file_atomic((fs::path(dir) / "spray.csv").string(),
                        "x_m,y_m,z_m,above_calm_m,class,free_surface\n" + spray_rows);
  // The spray edge: x forward of the transom, the spray's largest |y| (the planform envelope).
  std::string edge_csv = "x_m,abs_y_m\n";
  for (const auto& e : r.spray_edge) edge_csv += fmt::format("{:.6g},{:.6g}\n", e[0], e[1]);
  io::write_file_atomic((fs::path(dir) / "spray_edge.csv").string(), edge_csv);
  std::string st_csv = "x_m,abs_y_m\n";
  for (const auto& p : r.mean.stagnation_points) st_csv += fmt::format("{:.6g},{:.6g}\n", p[0], p[1]);
  io::write_file_atomic((fs::path(dir) / "stagnation.csv").string(), st_csv);
  return r;
}

} // namespace froude
