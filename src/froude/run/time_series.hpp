#pragma once
// A run's time series: gauges/NAME.csv, then the floating bodies' bodies/NAME.csv, joints/NAME.csv
// (the joints named in the case) and loads/NAME.csv, in that order (solver/body_output.hpp says
// what their rows hold). One place for the uniform run's loop and the refined run's.
#include <functional>
#include <memory>
#include <vector>

#include "froude/gauges/gauges.hpp"
#include "froude/run/run_output.hpp"
#include "froude/solver/body_loads.hpp"
#include "froude/solver/floating_bodies.hpp"

namespace froude {

std::vector<CsvFile> gauge_files(const std::vector<std::unique_ptr<Gauge>>& gauges);
std::vector<CsvFile> body_files(const BodySystemSpec& spec);

// The rows of body_files' files now (loads(b): body b's loads, gathered over the ranks in a
// partitioned run; collective there, so every rank calls this).
std::vector<std::vector<double>> body_rows(const Simulation& sim, const BodySystemSpec& spec,
                                           const std::function<BodyLoads(std::size_t)>& loads);

} // namespace froude
