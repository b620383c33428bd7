#include "preprocessing_commands.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "froude/geometry/body_mass.hpp"
#include "froude/geometry/mesh_particles.hpp"
#include "froude/geometry/mesh_transform.hpp"
#include "froude/geometry/mesh_validation.hpp"
#include "froude/io/summary_json.hpp"
#include "froude/io/vtp_writer.hpp"
#include "froude/io/input_error.hpp"
#include "froude/towtank/hydrostatics.hpp"
#include "froude/towtank/planing_hulls.hpp"

namespace froude::cli {
namespace {

constexpr double kDeg = M_PI / 180;

std::array<double, 3> triple(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// A mesh that particles or hydrostatics can be computed from: read and checked.
TriangleMesh read_solid(const std::string& path) {
  TriangleMesh m = read_stl(path);
  require_solid(m, path);
  return m;
}

void print_mass(const MassProperties& mp) {
  std::printf("mass                %.6g kg\n", mp.mass);
  std::printf("centre of gravity   (%.6g, %.6g, %.6g) m\n", mp.cog[0], mp.cog[1], mp.cog[2]);
  for (int i = 0; i < 3; ++i)
    std::printf("%s[%12.6g %12.6g %12.6g] kg m2\n", i == 0 ? "inertia about CoG   " : "                    ",
                mp.inertia[i][0], mp.inertia[i][1], mp.inertia[i][2]);
  std::printf("radii of gyration   %.6g, %.6g, %.6g m\n", std::sqrt(mp.inertia[0][0] / mp.mass),
              std::sqrt(mp.inertia[1][1] / mp.mass), std::sqrt(mp.inertia[2][2] / mp.mass));
}

} // namespace

void PreprocessingCommands::add_to(CLI::App& app) {
  mesh_ = app.add_subcommand("mesh", "check an STL mesh (closed, oriented, self-intersections), volume, mass properties");
  mesh_->add_option("stl", stl_, "STL file (binary or ASCII)")->required();
  auto* dens = mesh_->add_option("--density", density_, "fill with this density (kg/m3): mass, CoG, inertia")
                   ->check(CLI::PositiveNumber);
  mesh_->add_option("--mass", mass_, "or give the mass (kg): uniform density = mass / volume")
      ->check(CLI::PositiveNumber)->excludes(dens);
  mesh_->add_option("--cog", cog_, "measured centre of gravity X,Y,Z (m), overrides the uniform body's")
      ->delimiter(',')->expected(3);
  mesh_->add_option("--gyration", gyration_, "measured radii of gyration KX,KY,KZ about the CoG (m)")
      ->delimiter(',')->expected(3)->check(CLI::PositiveNumber);

  hull_ = app.add_subcommand("hull", "write a parametric planing hull as STL: prismatic, fridsma or c1 (docs/hulls.md)");
  hull_->add_option("kind", kind_, "prismatic | fridsma | c1")->required()->check(CLI::IsMember({"prismatic", "fridsma", "c1"}));
  hull_->add_option("-o,--out", out_, "STL file to write")->required();
  hull_->add_option("--length", length_, "prismatic: overall length, transom to stem (m, default 2.414)")->check(CLI::PositiveNumber);
  hull_->add_option("--beam", beam_, "prismatic: chine beam (m, default 0.6274)")->check(CLI::PositiveNumber);
  hull_->add_option("--deadrise", deadrise_deg_, "prismatic, fridsma: deadrise (deg; defaults 17.2, 20)")
      ->check(CLI::Range(1.0, 60.0));
  hull_->add_option("--bow-length", bow_length_, "prismatic: length of the elliptical bow (m, default one beam; 0 = flat bow)")
      ->check(CLI::NonNegativeNumber);
  hull_->add_option("--topside", topside_, "prismatic: topside depth above the chine (m, default half the beam)")
      ->check(CLI::PositiveNumber);
  hull_->add_option("--length-beam-ratio", lb_, "fridsma: L/b (the models: 4, 5, 6; default 5)")->check(CLI::Range(1.5, 12.0));

  hydro_ = app.add_subcommand("hydrostatics", "floating draft and trim of a hull for a mass and centre of gravity");
  hydro_->add_option("stl", stl_, "hull STL (metres; x forward, y to port, z up)")->required();
  hydro_->add_option("--mass", mass_, "mass (kg)")->required()->check(CLI::PositiveNumber);
  hydro_->add_option("--cog", cog_, "centre of gravity X,Y,Z (m)")->required()->delimiter(',')->expected(3);
  hydro_->add_option("--rho", rho_, "water density (kg/m3, default 1000)")->check(CLI::PositiveNumber);
  hydro_->add_flag("--json", json_, "print one JSON object (and nothing else) on stdout");

  fill_ = app.add_subcommand("fill", "particles from a closed mesh on a lattice, with the volume error; ParaView file");
  fill_->add_option("stl", stl_, "closed STL (metres)")->required();
  fill_->add_option("--dp", dp_, "particle spacing (m)")->required()->check(CLI::PositiveNumber);
  auto* layers = fill_->add_option("--layers", layers_, "surface layers (default 3)")->check(CLI::PositiveNumber);
  fill_->add_flag("--solid", solid_, "fill the whole solid")->excludes(layers);
  fill_->add_option("--dim", dim_, "2 (the section y = 0) or 3 (default)")->check(CLI::IsMember({2, 3}));
  fill_->add_option("--lattice", lattice_, "centred (default) or nodes")->check(CLI::IsMember({"centred", "nodes"}));
  fill_->add_option("--origin", origin_, "lattice origin X,Y,Z (m, default 0,0,0)")->delimiter(',')->expected(3);
  fill_->add_option("-o,--out", out_, "write the particles to this .vtp file");
}

int PreprocessingCommands::run() const {
  if (*mesh_) return mesh();
  if (*hull_) return hull();
  if (*hydro_) return hydrostatics();
  if (*fill_) return fill();
  return -1;
}

int PreprocessingCommands::mesh() const {
  const TriangleMesh m = read_stl(stl_);
  const MeshProperties p = mesh_properties(m);
  std::printf("file                %s (%s STL)\n", stl_.c_str(), m.binary ? "binary" : "ASCII");
  std::printf("triangles           %zu (%zu degenerate dropped)\n", m.triangles.size(), m.degenerate_dropped);
  std::printf("vertices            %zu (after merging equal ones)\n", m.vertices.size());
  std::printf("bounding box        [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g]\n", p.lo[0], p.hi[0], p.lo[1], p.hi[1],
              p.lo[2], p.hi[2]);
  std::printf("surface area        %.6g\n", p.area);
  std::printf("closed              %s (%zu open edges, %zu edges shared by more than two triangles)\n",
              p.closed() ? "yes" : "no", p.boundary_edges, p.non_manifold_edges);
  std::printf("oriented            %s (%zu edges walked the same way by both triangles)\n",
              p.oriented() ? "yes" : "no", p.flipped_edges);
  if (p.oriented()) {
    const MeshDefects d = find_mesh_defects(m);
    std::printf("self-intersections  %zu pairs of faces (%zu faces)\n", d.intersecting_pairs, d.intersecting_faces);
  }
  if (p.closed()) {
    std::printf("volume              %.6g%s\n", std::abs(p.volume), p.volume < 0 ? " (normals point inwards)" : "");
    std::printf("volume centroid     (%.6g, %.6g, %.6g)\n", p.centroid[0], p.centroid[1], p.centroid[2]);
  }
  if (density_ > 0 || mass_ > 0) {
    BodyMassInput in;
    if (density_ > 0) in.density = density_;
    if (mass_ > 0) in.mass = mass_;
    if (!cog_.empty()) in.cog = triple(cog_);
    if (!gyration_.empty()) in.gyration = triple(gyration_);
    const MassProperties mp = body_mass_properties(p, in, stl_);
    std::printf("density             %.6g kg/m3 (file units taken as metres)\n", mp.mass / std::fabs(p.volume));
    print_mass(mp);
  } else if (!cog_.empty() || !gyration_.empty()) {
    throw InputError(fmt::format("{}: --cog and --gyration need --mass or --density", stl_));
  }
  std::printf("(units: those of the file)\n");
  return 0;
}

int PreprocessingCommands::hull() const {
  const bool prismatic = kind_ == "prismatic", fridsma = kind_ == "fridsma";
  const auto refuse = [&](const char* option, bool allowed) {
    if (!allowed && hull_->count(option))
      throw InputError(fmt::format("hull {}: option {} does not apply to this kind", kind_, option));
  };
  refuse("--length", prismatic);
  refuse("--beam", prismatic);
  refuse("--bow-length", prismatic);
  refuse("--topside", prismatic);
  refuse("--deadrise", prismatic || fridsma);
  refuse("--length-beam-ratio", fridsma);
  TriangleMesh m;
  std::string what;
  if (kind_ == "c1") {
    const C1HullSpec c;
    m = c1_hull(c);
    what = fmt::format("C1 reconstruction (LOA {} m, LWL {} m, BWL {} m): built from the Naples Systematic Series "
                       "parent's main data and deadrise distribution, not from the model's lines",
                       c.loa, c.lwl, c.bwl);
  } else {
    PrismaticHullSpec s;
    if (fridsma) {
      FridsmaHullSpec f;
      if (lb_ > 0) f.length_beam_ratio = lb_;
      if (deadrise_deg_ > 0) f.deadrise = deadrise_deg_ * kDeg;
      s = fridsma_spec(f);
      what = fmt::format("Fridsma (1969) model, L/b = {:.4g}, deadrise {:.4g} deg", f.length_beam_ratio, f.deadrise / kDeg);
    } else {
      if (length_ > 0) s.length = length_;
      if (beam_ > 0) s.beam = beam_;
      if (deadrise_deg_ > 0) s.deadrise = deadrise_deg_ * kDeg;
      s.bow_length = bow_length_ >= 0 ? bow_length_ : s.beam;
      s.topside = topside_ > 0 ? topside_ : 0.5 * s.beam;
      if (s.bow_length > s.length)
        throw InputError(fmt::format("hull prismatic: --bow-length {} m is longer than the hull ({} m)", s.bow_length, s.length));
      what = fmt::format("prismatic hull, deadrise {:.4g} deg", s.deadrise / kDeg);
    }
    m = prismatic_hull(s);
  }
  require_solid(m, "hull " + kind_);
  write_stl(m, out_, "froude hull " + kind_);
  const MeshProperties p = mesh_properties(m);
  std::printf("%s\n", what.c_str());
  std::printf("written             %s (%zu triangles)\n", out_.c_str(), m.triangles.size());
  std::printf("length x beam x depth  %.6g x %.6g x %.6g m\n", p.hi[0] - p.lo[0], p.hi[1] - p.lo[1], p.hi[2] - p.lo[2]);
  std::printf("volume              %.6g m3 (centroid %.6g, %.6g, %.6g m)\n", p.volume, p.centroid[0], p.centroid[1],
              p.centroid[2]);
  return 0;
}

int PreprocessingCommands::hydrostatics() const {
  HydrostaticsInput in{mass_, {cog_[0], cog_[1], cog_[2]}, rho_};
  const HydrostaticsResult r = solve_hydrostatics(read_solid(stl_), in, stl_);
  const std::vector<double> cb(r.centre_of_buoyancy, r.centre_of_buoyancy + 3),
      cf(r.centre_of_flotation, r.centre_of_flotation + 3);
  if (json_) {
    io::JsonSummary j;
    j.set("draft_m", r.draft);
    j.set("trim_deg", r.trim / kDeg);
    j.set("waterplane_height_m", r.waterplane_height);
    j.set("displaced_volume_m3", r.displaced_volume);
    j.set("displacement_kg", r.displaced_volume * rho_);
    j.set("centre_of_buoyancy_m", cb);
    j.set("waterplane_area_m2", r.waterplane_area);
    j.set("centre_of_flotation_m", cf);
    j.set("wetted_surface_m2", r.wetted_surface);
    j.set("bm_transverse_m", r.bm_transverse);
    j.set("bm_longitudinal_m", r.bm_longitudinal);
    j.set("gm_transverse_m", r.gm_transverse);
    j.set("gm_longitudinal_m", r.gm_longitudinal);
    std::fputs(j.str().c_str(), stdout);
    return 0;
  }
  std::printf("hull                  %s, %.6g kg at CoG (%.6g, %.6g, %.6g) m, rho %.6g kg/m3 (upright)\n", stl_.c_str(),
              mass_, in.cog[0], in.cog[1], in.cog[2], rho_);
  std::printf("draft                 %.6f m (waterplane to the lowest point of the hull)\n", r.draft);
  std::printf("trim                  %.4f deg (bow up positive)\n", r.trim / kDeg);
  std::printf("displaced volume      %.6g m3\n", r.displaced_volume);
  std::printf("centre of buoyancy    (%.6g, %.6g, %.6g) m\n", cb[0], cb[1], cb[2]);
  std::printf("waterplane area       %.6g m2, centre of flotation (%.6g, %.6g, %.6g) m\n", r.waterplane_area, cf[0],
              cf[1], cf[2]);
  std::printf("wetted surface        %.6g m2\n", r.wetted_surface);
  std::printf("BM transverse, long.  %.6g m, %.6g m\n", r.bm_transverse, r.bm_longitudinal);
  std::printf("GM transverse, long.  %.6g m, %.6g m\n", r.gm_transverse, r.gm_longitudinal);
  return 0;
}

int PreprocessingCommands::fill() const {
  const TriangleMesh m = read_solid(stl_);
  ParticleLattice L{{0, 0, 0}, dp_, lattice_ == "centred" ? 0.5 : 0.0, dim_};
  if (!origin_.empty()) L = {{origin_[0], origin_[1], origin_[2]}, L.dp, L.shift, L.dim};
  const int layers = layers_ > 0 ? layers_ : 3;
  const MeshFill fill = solid_ ? MeshFill::solid : MeshFill::surface;
  const MeshSolid solid(m, L, std::max(layers, 1) * dp_);
  MeshFillReport rep;
  const std::vector<MeshSite> sites = mesh_sites(solid, m, fill, layers, rep);
  std::printf("mesh                %s, dp %.6g m, %d-D, %s lattice\n", stl_.c_str(), dp_, dim_, lattice_.c_str());
  std::printf("particles           %zu (%s)\n", rep.particles,
              solid_ ? "the whole solid" : fmt::format("{} surface layers", layers).c_str());
  std::printf("lattice sites inside %zu: %.6g %s against the mesh's %.6g: error %+.3f %%\n", rep.inside_sites,
              rep.lattice_volume, dim_ == 3 ? "m3" : "m2", rep.mesh_volume, 100 * rep.volume_error());
  if (!out_.empty()) {
    std::vector<ParticleRecord> recs;
    recs.reserve(sites.size());
    for (const auto& s : sites) {
      ParticleRecord r;
      r.x = s.x; r.y = s.y; r.z = s.z;
      r.kind = ParticleKind::fixed_wall;
      recs.push_back(r);
    }
    const ParticleStore store(recs, {});
    io::write_vtp(out_, store, std::vector<float>(store.size(), 0.f));
    std::printf("written             %s\n", out_.c_str());
  }
  return 0;
}

} // namespace froude::cli
