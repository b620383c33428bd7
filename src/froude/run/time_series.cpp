#include "froude/run/time_series.hpp"

#include "froude/solver/body_output.hpp"

namespace froude {

std::vector<CsvFile> gauge_files(const std::vector<std::unique_ptr<Gauge>>& gauges) {
  std::vector<CsvFile> f;
  for (const auto& g : gauges) f.push_back({"gauges/" + g->name() + ".csv", {"time_s", g->column()}});
  return f;
}

std::vector<CsvFile> body_files(const BodySystemSpec& spec) {
  std::vector<CsvFile> f;
  for (const auto& b : spec.bodies) f.push_back({"bodies/" + b.body.name + ".csv", body_columns()});
  for (std::size_t j = 0; j < spec.joints.size(); ++j)
    if (spec.joint_reported[j]) f.push_back({"joints/" + spec.joints[j].name + ".csv", joint_columns()});
  for (const auto& b : spec.bodies) f.push_back({"loads/" + b.body.name + ".csv", load_columns()});
  return f;
}

std::vector<std::vector<double>> body_rows(const Simulation& sim, const BodySystemSpec& spec,
                                           const std::function<BodyLoads(std::size_t)>& loads) {
  std::vector<std::vector<double>> rows;
  const FloatingBodies* fb = sim.bodies();
  if (!fb) return rows;
  for (std::size_t b = 0; b < fb->size(); ++b) rows.push_back(body_row(sim.time(), *fb, b));
  const std::vector<bodies::Wrench> r = fb->reactions();
  for (std::size_t j = 0; j < r.size(); ++j)
    if (spec.joint_reported[j]) rows.push_back(joint_row(sim.time(), r[j]));
  for (std::size_t b = 0; b < fb->size(); ++b) rows.push_back(load_row(sim.time(), loads(b)));
  return rows;
}

} // namespace froude
