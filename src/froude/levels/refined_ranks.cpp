#include "froude/levels/refined_simulation.hpp"

// RefinedSimulation's collectives, for levels cut into slabs (levels/partitioned_levels.hpp):
// the sums and orders every rank must agree on, and the coupling's state made whole.
#include <algorithm>

namespace froude {

// The collectives of a partitioned run (each level's link reaches the same ranks; without one,
// this process is the whole run).
std::vector<std::vector<double>> RefinedSimulation::from_every_rank(const std::vector<double>& mine) const {
  SubdomainLink* link = levels_.front().link();
  return link ? link->all_gather(mine) : std::vector<std::vector<double>>{mine};
}

std::vector<double> RefinedSimulation::sum_over_ranks(std::vector<double> v) const {
  if (!levels_.front().link()) return v;
  std::vector<double> total(v.size(), 0.0);
  for (const std::vector<double>& part : from_every_rank(v))
    for (std::size_t q = 0; q < total.size() && q < part.size(); ++q) total[q] += part[q];
  return total;
}

double RefinedSimulation::sum_over_ranks(double v) const { return sum_over_ranks(std::vector<double>{v})[0]; }

double RefinedSimulation::max_over_ranks(double v) const {
  SubdomainLink* link = levels_.front().link();
  return link ? link->max_over_all(v) : v;
}

// Every rank applies what each rank's own particles' hysteresis decided (id, 0 or 1 pairs), so a
// particle's `within` state is the same wherever it goes.
void RefinedSimulation::share_within(std::size_t k, const std::vector<double>& changed) {
  std::vector<std::uint8_t>& within = within_[k];
  for (const std::vector<double>& part : from_every_rank(changed))
    for (std::size_t q = 0; q + 2 <= part.size(); q += 2) {
      const auto id = std::size_t(part[q]);
      if (id >= within.size()) within.resize(id + 1, 0);
      within[id] = std::uint8_t(part[q + 1]);
    }
}

// On several ranks a buffer particle's samples are on its owner and on the ranks that hold it as
// a ghost, the same where their epochs agree (each takes them as the owner does): the newest are
// the run's. Every rank gets the whole run's.
void RefinedSimulation::merge_samples(std::size_t k, RefinedState& st) const {
  if (!levels_.front().link()) return;
  constexpr std::size_t per = 11; // id, epoch, found, a[4], b[4]
  std::vector<double> mine{double(st.found[k].size())};
  for (std::size_t i = 0; i < st.found[k].size(); ++i) {
    if (st.sample_epochs[k][i] < 0) continue;
    mine.insert(mine.end(), {double(i), double(st.sample_epochs[k][i]), double(st.found[k][i])});
    mine.insert(mine.end(), &st.samples[k][8 * i], &st.samples[k][8 * i] + 8);
  }
  const std::vector<std::vector<double>> all = from_every_rank(mine);
  std::size_t size = 0;
  for (const std::vector<double>& part : all) size = std::max(size, std::size_t(part[0]));
  std::vector<float> samples(8 * size, 0.f);
  std::vector<std::uint8_t> found(size, 0);
  std::vector<std::int64_t> epochs(size, -1);
  for (const std::vector<double>& part : all)
    for (std::size_t q = 1; q + per <= part.size(); q += per) {
      const auto id = std::size_t(part[q]);
      const auto epoch = std::int64_t(part[q + 1]);
      if (epoch <= epochs[id]) continue;
      epochs[id] = epoch;
      found[id] = std::uint8_t(part[q + 2]);
      for (std::size_t f = 0; f < 8; ++f) samples[8 * id + f] = float(part[q + 3 + f]);
    }
  st.samples[k] = std::move(samples);
  st.found[k] = std::move(found);
  st.sample_epochs[k] = std::move(epochs);
}

} // namespace froude
