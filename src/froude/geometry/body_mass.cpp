#include "froude/geometry/body_mass.hpp"

#include <fmt/format.h>

#include <cmath>

#include "froude/io/input_error.hpp"

namespace froude {

MassProperties body_mass_properties(const MeshProperties& p, const BodyMassInput& in, const std::string& label) {
  if (!p.closed())
    throw InputError(fmt::format("{}: mass properties need a closed mesh ({} open edges, {} edges shared by more than "
                                 "two faces)", label, p.boundary_edges, p.non_manifold_edges));
  if (in.mass.has_value() == in.density.has_value())
    throw InputError(fmt::format("{}: give either a mass or a density for the body", label));
  const double v = std::fabs(p.volume);
  const double rho = in.density ? *in.density : *in.mass / v;
  if (!(rho > 0) || !std::isfinite(rho))
    throw InputError(fmt::format("{}: expected a positive mass or density", label));
  MassProperties mp = mass_properties(p, rho);
  if (in.cog) {
    const double d[3] = {(*in.cog)[0] - mp.cog[0], (*in.cog)[1] - mp.cog[1], (*in.cog)[2] - mp.cog[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) mp.inertia[i][j] += mp.mass * ((i == j ? d2 : 0.0) - d[i] * d[j]);
      mp.cog[i] = (*in.cog)[i];
    }
  }
  if (in.gyration) {
    for (int i = 0; i < 3; ++i) {
      const double k = (*in.gyration)[i];
      if (!(k > 0)) throw InputError(fmt::format("{}: radii of gyration must be positive", label));
      for (int j = 0; j < 3; ++j) mp.inertia[i][j] = i == j ? mp.mass * k * k : 0.0;
    }
  }
  return mp;
}

} // namespace froude
