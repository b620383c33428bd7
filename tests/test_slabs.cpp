// The decomposition into slabs: cuts that balance the load as whole columns allow, the
// halo columns of each slab (across the periodic seam too; one column, or mDBC's wider halo), and
// the imbalance measure. Reference:
// hand-worked cuts of small load profiles (exact).
#include <gtest/gtest.h>

#include <stdexcept>

#include "froude/parallel/slabs.hpp"

namespace froude::parallel {
namespace {

TEST(Slabs, EvenLoadsCutEvenly) {
  const std::vector<double> load(12, 1.0);
  const Slabs s = balance_slabs(load, 3, false);
  EXPECT_EQ(s.cut, (std::vector<int>{0, 4, 8, 12}));
  EXPECT_EQ(s.owner(0), 0);
  EXPECT_EQ(s.owner(4), 1);
  EXPECT_EQ(s.owner(11), 2);
}

TEST(Slabs, SkewedLoadsGiveNarrowSlabsWhereTheLoadIs) {
  // A water column at the left of a long tank: 90 % of the load in the first 3 of 10 columns.
  const std::vector<double> load{30, 30, 30, 2, 2, 2, 1, 1, 1, 1};
  const Slabs s = balance_slabs(load, 2, false);
  EXPECT_EQ(s.cut, (std::vector<int>{0, 2, 10})); // 60 | 40: the nearest whole-column cut to 50
  const Slabs t = balance_slabs(load, 4, false);
  EXPECT_EQ(t.cut, (std::vector<int>{0, 1, 2, 3, 10}));
}

TEST(Slabs, EverySlabKeepsAColumnEvenWithoutLoad) {
  const std::vector<double> load{0, 0, 0, 0, 10};
  const Slabs s = balance_slabs(load, 3, false);
  EXPECT_EQ(s.cut.front(), 0);
  EXPECT_EQ(s.cut.back(), 5);
  for (int r = 0; r < 3; ++r) EXPECT_GE(s.cut[std::size_t(r) + 1] - s.cut[std::size_t(r)], 1);
  EXPECT_THROW(balance_slabs(load, 6, false), std::invalid_argument);
}

TEST(Slabs, HaloColumnsAreTheNeighbouringSlabsEdges) {
  Slabs s;
  s.cut = {0, 4, 8, 12};
  EXPECT_EQ(s.ghost_ranks(3), (std::vector<int>{1}));  // last column of slab 0: a halo of slab 1
  EXPECT_EQ(s.ghost_ranks(4), (std::vector<int>{0}));  // first of slab 1: a halo of slab 0
  EXPECT_TRUE(s.ghost_ranks(5).empty());
  EXPECT_TRUE(s.ghost_ranks(0).empty());               // not periodic: nothing across the ends
  s.periodic = true;
  EXPECT_EQ(s.ghost_ranks(0), (std::vector<int>{2}));  // across the seam
  EXPECT_EQ(s.ghost_ranks(11), (std::vector<int>{0}));
}

TEST(Slabs, OneColumnSlabIsAHaloOfBothNeighboursOnce) {
  Slabs s;
  s.cut = {0, 3, 4, 7};
  EXPECT_EQ(s.ghost_ranks(3), (std::vector<int>{2, 0}));
  s.cut = {0, 2, 3}; // two slabs, periodic: column 2 borders slab 0 on both sides
  s.periodic = true;
  EXPECT_EQ(s.ghost_ranks(2), (std::vector<int>{0}));
}

TEST(Slabs, WiderHaloReachesTheSlabsSeveralColumnsAway) {
  // mDBC's halo: two columns on each side of a slab.
  Slabs s;
  s.cut = {0, 4, 5, 9};
  s.halo = 2;
  EXPECT_EQ(s.ghost_ranks(3), (std::vector<int>{1, 2}));    // one column from slab 1, two from slab 2
  EXPECT_EQ(s.ghost_ranks(2), (std::vector<int>{1}));       // two columns from slab 1
  EXPECT_TRUE(s.ghost_ranks(1).empty());
  EXPECT_EQ(s.ghost_ranks(4), (std::vector<int>{2, 0}));    // the one-column slab: both neighbours
  EXPECT_EQ(s.ghost_ranks(6), (std::vector<int>{1}));       // two columns from slab 1's only one
  s.periodic = true;
  EXPECT_EQ(s.ghost_ranks(0), (std::vector<int>{2}));       // across the seam, two deep
  EXPECT_EQ(s.ghost_ranks(1), (std::vector<int>{2}));
  EXPECT_EQ(s.ghost_ranks(8), (std::vector<int>{0}));
}

TEST(Slabs, HaloForMdbcCoversTheGhostNodesSupport) {
  // support 0.048, cells 0.05 wide: one column for DBC; with ghost nodes up to 0.07 from their
  // particles mDBC needs ceil((0.07 + 0.048) / 0.05) = 3.
  EXPECT_EQ(halo_columns_for(false, 0.07, 0.048, 0.05), 1);
  EXPECT_EQ(halo_columns_for(true, 0.07, 0.048, 0.05), 3);
  EXPECT_EQ(halo_columns_for(true, 0.0, 0.048, 0.05), 1);
  EXPECT_EQ(halo_columns_for(true, 0.052, 0.048, 0.05), 2); // exactly two cells
}

TEST(Slabs, ImbalanceIsLargestOverMean) {
  EXPECT_DOUBLE_EQ(imbalance(std::vector<double>{1, 1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(imbalance(std::vector<double>{1, 2, 3}), 1.5);
  EXPECT_DOUBLE_EQ(imbalance(std::vector<double>{0, 0}), 1.0);
}

} // namespace
} // namespace froude::parallel
