#include "froude/run/run_output.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "froude/gauges/free_surface.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;

// The folders that hold CSV series; each is emptied when a fresh run starts.
constexpr const char* kSeriesFolders[] = {"gauges", "bodies", "joints"};

} // namespace

RunOutput::RunOutput(const std::string& dir, const std::vector<CsvFile>& files) : dir_(dir) {
  for (const char* sub : {"snapshots", "checkpoints"}) {
    fs::create_directories(fs::path(dir) / sub);
    // A rerun into the same folder must not leave files of the previous run behind.
    for (const auto& e : fs::directory_iterator(fs::path(dir) / sub)) fs::remove_all(e.path());
  }
  for (const char* sub : kSeriesFolders) fs::remove_all(fs::path(dir) / sub);
  for (const auto& f : files) fs::create_directories((fs::path(dir) / f.path).parent_path());
  fs::remove_all(fs::path(dir) / "instability");
  pvd_ = std::make_unique<io::PvdSeries>((fs::path(dir) / "snapshots" / "particles.pvd").string());
  open_log(false);
  for (const auto& f : files) csv_.push_back(std::make_unique<io::CsvSeries>((fs::path(dir) / f.path).string(), f.columns));
}

RunOutput::RunOutput(const std::string& dir, const std::vector<CsvFile>& files, const RunSchedule& at) : dir_(dir) {
  const fs::path snaps = fs::path(dir) / "snapshots";
  fs::create_directories(snaps);
  io::PvdSeries::Entries entries;
  std::set<std::string> keep{"particles.pvd"};
  for (std::size_t i = 0; i < at.snapshot_files.size(); ++i) {
    entries.emplace_back(at.snapshot_times[i], at.snapshot_files[i]);
    keep.insert(fs::path(at.snapshot_files[i]).stem().string()); // a .pvtp's pieces share its stem
  }
  // Snapshots written after the checkpoint are written again, identically, by this run.
  auto kept = [&](const fs::path& f) {
    const std::string name = f.filename().string(), stem = f.stem().string();
    return keep.count(name) || keep.count(stem) || keep.count(stem.substr(0, stem.rfind("_r")));
  };
  for (const auto& e : fs::directory_iterator(snaps))
    if (!kept(e.path())) fs::remove_all(e.path());
  pvd_ = std::make_unique<io::PvdSeries>((snaps / "particles.pvd").string(), std::move(entries), at.snapshot_parts);
  pvd_->write();
  fs::remove_all(fs::path(dir) / "instability");
  open_log(true);
  for (std::size_t i = 0; i < files.size(); ++i)
    csv_.push_back(std::make_unique<io::CsvSeries>((fs::path(dir) / files[i].path).string(), at.csv_bytes[i]));
}

void RunOutput::open_log(bool append) {
  auto file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>((fs::path(dir_) / "run.log").string(), !append);
  auto err_sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  err_sink->set_pattern("%v");
  file_sink->set_pattern("[%Y-%m-%d %H:%M:%S] %v");
  log_ = std::make_shared<spdlog::logger>("froude", spdlog::sinks_init_list{file_sink, err_sink});
  log_->flush_on(spdlog::level::info);
}

namespace {

// The particles and their images across one mirror plane per mirrored axis (every combination:
// 2, 4 or 8 copies), boundary particles first as in the store; `source` gets each output
// particle's index in the store, so that per-particle fields follow.
ParticleStore with_mirror_images(const ParticleStore& s, const Domain& d, std::vector<std::size_t>& source) {
  ParticleStore out;
  source.clear();
  const std::size_t copies = std::size_t(1) << d.mirror_count(), nb = s.boundary_count();
  auto add = [&](std::size_t i, std::size_t image) {
    double x[3] = {s.x[i], s.y[i], s.z[i]};
    float v[3] = {s.vx[i], s.vy[i], s.vz[i]};
    // A particle on the planes it is reflected across is written once.
    if (image != 0 && !d.mirror_image(image, x, v, 0.5 * CellImage::kOnPlane)) return false;
    out.x.push_back(x[0]); out.y.push_back(x[1]); out.z.push_back(x[2]);
    out.vx.push_back(v[0]); out.vy.push_back(v[1]); out.vz.push_back(v[2]);
    out.rho.push_back(s.rho[i]); out.id.push_back(s.id[i]); out.kind.push_back(s.kind[i]);
    source.push_back(i);
    return true;
  };
  std::size_t walls = 0;
  for (std::size_t m = 0; m < copies; ++m)
    for (std::size_t i = 0; i < nb; ++i) walls += add(i, m) ? 1 : 0;
  for (std::size_t m = 0; m < copies; ++m)
    for (std::size_t i = nb; i < s.size(); ++i) add(i, m);
  out.set_boundary_count(walls);
  return out;
}

template <class T>
std::vector<T> gathered(const std::vector<T>& v, const std::vector<std::size_t>& source) {
  std::vector<T> out(source.size());
  for (std::size_t k = 0; k < source.size(); ++k) out[k] = v[source[k]];
  return out;
}

} // namespace

std::string snapshot_piece_name(std::int64_t k, int rank, int level) {
  return level < 0 ? fmt::format("particles_{:05d}_r{:04d}.vtp", k, rank)
                   : fmt::format("particles_{:05d}_level{}_r{:04d}.vtp", k, level, rank);
}

std::string snapshot_path(const std::string& run_dir, const std::string& name) {
  return (fs::path(run_dir) / "snapshots" / name).string();
}

void RunOutput::snapshot(const Simulation& sim, const SnapshotOptions& o) {
  const std::string name = fmt::format("particles_{:05d}.vtp", pvd_->entries().size());
  write_snapshot_file(snapshot_path(dir_, name), sim, o);
  pvd_->add(sim.time(), name);
}

void RunOutput::add_snapshot(double time, const std::string& name, int part) { pvd_->add(time, name, part); }

void RunOutput::add_pieces(double time, std::int64_t k, int ranks, int level) {
  const std::string name = level < 0 ? fmt::format("particles_{:05d}.pvtp", k)
                                     : fmt::format("particles_{:05d}_level{}.pvtp", k, level);
  std::vector<std::string> pieces;
  for (int r = 0; r < ranks; ++r) pieces.push_back(snapshot_piece_name(k, r, level));
  std::vector<io::VtpField> extra{{"free_surface", {}, {1}, {}}};
  if (level >= 0) extra.push_back({"level", {}, {1}, {}});
  io::write_pvtp(snapshot_path(dir_, name), pieces, extra);
  pvd_->add(time, name, std::max(level, 0));
}

SnapshotOptions snapshot_options(const CaseConfig& c) {
  SnapshotOptions so;
  so.mirror = c.output_mirror;
  so.free_surface_only = c.output_free_surface_only;
  if (c.output_region) {
    so.region = true;
    for (int a = 0; a < 3; ++a) { so.lo[a] = c.output_region->min[a]; so.hi[a] = c.output_region->max[a]; }
  }
  return so;
}

void write_snapshot_file(const std::string& path, const Simulation& sim, const SnapshotOptions& o) {
  // The free-surface flag of every particle (gauges/free_surface.hpp), for ParaView and the
  // spray analysis.
  const FreeSurface fsf = detect_free_surface(sim);
  const ParticleStore& s = sim.particles();
  std::vector<std::size_t> source;
  ParticleStore all;
  if (o.mirror && sim.domain().any_mirror()) {
    all = with_mirror_images(s, sim.domain(), source);
  } else if (o.region || o.free_surface_only || o.owned_only) {
    source.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) source[i] = i;
    all = s;
  }
  if (o.region || o.free_surface_only || o.owned_only) {
    // Keep the particles inside the region and, with free_surface_only, the free surface and the bodies.
    const bool bodies = !s.body.empty();
    std::vector<std::size_t> kept;
    std::size_t walls = 0;
    for (std::size_t k = 0; k < source.size(); ++k) {
      const std::size_t i = source[k];
      const double x[3] = {all.x[k], all.y[k], all.z[k]};
      bool in = true;
      for (int a = 0; a < 3 && o.region; ++a) in = in && x[a] >= o.lo[a] && x[a] <= o.hi[a];
      if (o.free_surface_only) in = in && (i < s.boundary_count() ? bodies && s.body[i] != 0 : fsf.flag[i] != 0);
      if (o.owned_only) in = in && !s.is_ghost(i);
      if (!in) continue;
      kept.push_back(k);
      walls += k < all.boundary_count() ? 1 : 0;
    }
    ParticleStore cut;
    std::vector<std::size_t> cut_source;
    for (std::size_t k : kept) {
      cut.x.push_back(all.x[k]); cut.y.push_back(all.y[k]); cut.z.push_back(all.z[k]);
      cut.vx.push_back(all.vx[k]); cut.vy.push_back(all.vy[k]); cut.vz.push_back(all.vz[k]);
      cut.rho.push_back(all.rho[k]); cut.id.push_back(all.id[k]); cut.kind.push_back(all.kind[k]);
      cut_source.push_back(source[k]);
    }
    cut.set_boundary_count(walls);
    all = std::move(cut);
    source = std::move(cut_source);
  }
  const bool whole = source.empty() && !(o.region || o.free_surface_only || o.owned_only ||
                                         (o.mirror && sim.domain().any_mirror()));
  std::vector<io::VtpField> fields{{"free_surface", {}, whole ? fsf.flag : gathered(fsf.flag, source), {}}};
  if (o.level >= 0) fields.push_back({"level", {}, std::vector<std::uint8_t>((whole ? s : all).size(), std::uint8_t(o.level)), {}});
  if (whole) io::write_vtp(path, s, sim.pressures(), fields);
  else io::write_vtp(path, all, gathered(sim.pressures(), source), fields);
}

void RunOutput::flush() {
  for (auto& c : csv_) c->flush();
}

void RunOutput::record(RunSchedule& s) {
  flush();
  s.csv_bytes.clear();
  for (const auto& c : csv_) s.csv_bytes.push_back(c->bytes());
  s.snapshot_times.clear();
  s.snapshot_files.clear();
  for (const auto& [t, f] : pvd_->entries()) {
    s.snapshot_times.push_back(t);
    s.snapshot_files.push_back(f);
  }
  s.snapshot_parts = pvd_->parts();
}

std::string RunOutput::checkpoint_dir() const { return (fs::path(dir_) / "checkpoints").string(); }

std::string RunOutput::write_neighbourhood(const Simulation& sim, const Instability& what, double radius) {
  const ParticleStore& all = sim.particles();
  const std::vector<float> p_all = sim.pressures();
  ParticleStore near;
  std::vector<float> press;
  std::size_t nb = 0;
  const double* c = what.position;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double dx = all.x[i] - c[0], dy = all.y[i] - c[1], dz = all.z[i] - c[2];
    // The offending particle itself is always included, even with non-finite values.
    if (!(dx * dx + dy * dy + dz * dz <= radius * radius) && all.id[i] != what.id) continue;
    near.x.push_back(all.x[i]); near.y.push_back(all.y[i]); near.z.push_back(all.z[i]);
    near.vx.push_back(all.vx[i]); near.vy.push_back(all.vy[i]); near.vz.push_back(all.vz[i]);
    near.rho.push_back(all.rho[i]); near.id.push_back(all.id[i]); near.kind.push_back(all.kind[i]);
    press.push_back(p_all[i]);
    if (i < all.boundary_count()) ++nb;
  }
  near.set_boundary_count(nb);
  const fs::path d = fs::path(dir_) / "instability";
  fs::create_directories(d);
  const std::string path = (d / "neighbourhood.vtp").string();
  io::write_vtp(path, near, press);
  return path;
}

} // namespace froude
