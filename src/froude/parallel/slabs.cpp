#include "froude/parallel/slabs.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace froude::parallel {

int Slabs::owner(int column) const {
  const auto it = std::upper_bound(cut.begin(), cut.end(), column);
  return std::clamp(int(it - cut.begin()) - 1, 0, ranks() - 1);
}

std::vector<int> Slabs::ghost_ranks(int column) const {
  std::vector<int> out;
  const int n = columns(), me = owner(column);
  for (int d = 1; d <= halo; ++d)
    for (int side : {-1, +1}) {
      int c = column - side * d; // the column is a halo of the slab d columns on its other side
      if (c < 0 || c >= n) {
        if (!periodic) continue;
        c = ((c % n) + n) % n;
      }
      const int r = owner(c);
      if (r != me && std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    }
  return out;
}

int halo_columns_for(bool mdbc, double ghost_reach, double support, double cell_side) {
  if (!mdbc) return 1;
  return std::max(1, int(std::ceil((ghost_reach + support) / cell_side - 1e-9)));
}

std::vector<std::vector<int>> Slabs::ghost_table() const {
  std::vector<std::vector<int>> t(static_cast<std::size_t>(columns()));
  for (int c = 0; c < columns(); ++c) t[std::size_t(c)] = ghost_ranks(c);
  return t;
}

Slabs balance_slabs(std::span<const double> column_load, int ranks, bool periodic,
                    const std::vector<std::pair<int, int>>& keep_whole) {
  const int n = int(column_load.size());
  if (ranks < 1 || n < ranks)
    throw std::invalid_argument("cannot cut " + std::to_string(n) + " cell columns into " + std::to_string(ranks) +
                                " slabs: use fewer ranks or a finer dp");
  Slabs s;
  s.periodic = periodic;
  s.cut.assign(std::size_t(ranks) + 1, 0);
  s.cut.back() = n;
  const double total = std::accumulate(column_load.begin(), column_load.end(), 0.0);
  double run = 0;
  int c = 0;
  for (int k = 1; k < ranks; ++k) {
    const double target = total * k / ranks;
    // Leave at least one column for each slab still to come, take at least one for this one.
    const int lo = s.cut[std::size_t(k - 1)] + 1, hi = n - (ranks - k);
    c = std::max(c, lo);
    run = std::accumulate(column_load.begin(), column_load.begin() + c, 0.0);
    // Advance while taking the next column brings the running load closer to the target.
    while (c < hi && std::abs(run + column_load[std::size_t(c)] - target) <= std::abs(run - target)) {
      run += column_load[std::size_t(c)];
      ++c;
    }
    // A cut between columns c - 1 and c splits [a, b] when a < c <= b: move it to a side.
    for (const auto& [a, b] : keep_whole) {
      if (!(a < c && c <= b)) continue;
      const bool up_ok = b + 1 <= hi, down_ok = a >= lo;
      if (!up_ok && !down_ok)
        throw std::invalid_argument("cannot cut " + std::to_string(n) + " cell columns into " + std::to_string(ranks) +
                                    " slabs without splitting an open boundary's zone: use fewer ranks");
      c = up_ok && (!down_ok || b + 1 - c <= c - a) ? b + 1 : a;
    }
    s.cut[std::size_t(k)] = c;
  }
  return s;
}

double imbalance(std::span<const double> rank_load) {
  if (rank_load.empty()) return 1.0;
  const double mean = std::accumulate(rank_load.begin(), rank_load.end(), 0.0) / double(rank_load.size());
  const double mx = *std::max_element(rank_load.begin(), rank_load.end());
  return mean > 0 ? mx / mean : 1.0;
}

} // namespace froude::parallel
