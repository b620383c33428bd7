#pragma once
// The hull of a tow: its mesh in the hull frame (metres; x forward from the transom, y to port, z
// up from the keel), main dimensions, the mesh hydrostatics at the tow's mass and CoG, and the
// inputs Savitsky's method takes from it (chine beam, deadrise by the documented rule).
#include <array>
#include <string>

#include "froude/geometry/stl_mesh.hpp"
#include "froude/towtank/hydrostatics.hpp"
#include "froude/towtank/tow_config.hpp"

namespace froude {

struct TowHullModel {
  TriangleMesh mesh;
  std::string description;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}; // bounding box, hull frame
  double loa = 0, max_beam = 0;
  HydrostaticsResult hydro;
  double lwl = 0, bwl = 0;        // waterline length and beam at the static float (m)
  double savitsky_beam = 0;       // chine beam for Savitsky (m)
  double deadrise = 0;            // rad, for Savitsky
  std::string deadrise_rule;      // how it was found
  std::array<double, 3> towing_point{}; // hull frame
  std::array<double, 3> gyration{};     // radii about the CoG, hull axes (given or default)
  // Its own mirror image across the centre plane y = 0 (parametric hulls always; a mesh if it is):
  // its conforming particles are then made for one side and mirrored (case key symmetric_about).
  bool symmetric = false;
};

// Builds (or reads) the hull, checks the CoG and towing point against its bounding box and
// solves its hydrostatics. Throws InputError naming the tow file and the key.
TowHullModel make_tow_hull(const TowConfig& c);

// The deadrise (rad) of a hull mesh's bottom at station x: the slope of the lowest surface between
// 15 % and 60 % of the station's half-beam, found with vertical rays. NaN if the rays miss.
double measured_deadrise(const TriangleMesh& m, double x);

} // namespace froude
