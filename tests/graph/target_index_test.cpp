#include "core/graph/target_index.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "core/graph/cheapest_edges.h"

namespace choros {
namespace {

// W(u, v) = |source u - target v| over points with small integer coordinates: many exact ties in
// the distances (equal sums of squares give equal square roots) and many identical points.
class PointRows final : public CostRows {
 public:
  PointRows(std::vector<Eigen::VectorXd> sources, std::vector<Eigen::VectorXd> targets)
      : sources_(std::move(sources)), targets_(std::move(targets)) {}
  [[nodiscard]] int size() const override { return static_cast<int>(sources_.size()); }
  void Row(int u, double* row) const override {
    for (int v = 0; v < size(); ++v) row[v] = Cost(u, v);
  }
  [[nodiscard]] double Cost(int u, int v) const override {
    return (sources_[static_cast<size_t>(u)] - targets_[static_cast<size_t>(v)]).norm();
  }
  [[nodiscard]] int point_dimension() const override {
    return static_cast<int>(sources_[0].size());
  }
  [[nodiscard]] const double* SourcePoint(int u) const override {
    return sources_[static_cast<size_t>(u)].data();
  }
  [[nodiscard]] const double* TargetPoint(int v) const override {
    return targets_[static_cast<size_t>(v)].data();
  }
  // The same costs as a dense matrix, for the row-reading path.
  [[nodiscard]] Eigen::MatrixXd Matrix() const {
    Eigen::MatrixXd costs(size(), size());
    for (int u = 0; u < size(); ++u) {
      for (int v = 0; v < size(); ++v) costs(u, v) = Cost(u, v);
    }
    return costs;
  }

 private:
  std::vector<Eigen::VectorXd> sources_, targets_;
};

// n sources and n targets in `dimension` coordinates drawn from [0, levels): with few levels most
// points repeat. `copies` > 1 repeats the first n / copies points (copies of a take).
PointRows RandomPoints(int n, int dimension, int levels, int copies, std::mt19937& rng) {
  std::vector<Eigen::VectorXd> sources, targets;
  const int distinct = std::max(1, n / copies);
  for (int k = 0; k < n; ++k) {
    if (k >= distinct) {
      sources.push_back(sources[static_cast<size_t>(k % distinct)]);
      targets.push_back(targets[static_cast<size_t>(k % distinct)]);
      continue;
    }
    Eigen::VectorXd s(dimension), t(dimension);
    for (int i = 0; i < dimension; ++i) {
      s[i] = static_cast<double>(rng() % static_cast<unsigned>(levels));
      t[i] = static_cast<double>(rng() % static_cast<unsigned>(levels));
    }
    sources.push_back(s);
    targets.push_back(t);
  }
  return PointRows(std::move(sources), std::move(targets));
}

// Brute force: the open, active, allowed targets of `from` after `after`, ascending (cost, to).
std::vector<RankedTarget> AllAfter(const CostRows& rows, int from, const RankedTarget* after,
                                   const std::vector<bool>& open,
                                   const std::vector<int>& forbidden) {
  std::vector<RankedTarget> all;
  for (int v = 0; v < rows.size(); ++v) {
    if (!open[static_cast<size_t>(v)] ||
        std::binary_search(forbidden.begin(), forbidden.end(), v)) {
      continue;
    }
    const RankedTarget t{rows.Cost(from, v), v};
    if (after == nullptr || CheaperTarget(*after, t)) all.push_back(t);
  }
  std::sort(all.begin(), all.end(), CheaperTarget);
  return all;
}

// The same candidates (cost, from, to) in the same order.
void ExpectSameOrder(const std::vector<CandidateEdge>& got,
                     const std::vector<CandidateEdge>& expected, int trial) {
  ASSERT_EQ(got.size(), expected.size()) << "trial " << trial;
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(std::tie(got[i].cost, got[i].from, got[i].to),
              std::tie(expected[i].cost, expected[i].from, expected[i].to))
        << "trial " << trial << " candidate " << i;
  }
}

}  // namespace

TEST(TargetIndex, SelectsTheCheapestTargetsLikeBruteForce) {
  std::mt19937 rng(17);
  int exhausted = 0, more = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 120);
    const int dimension = 1 + static_cast<int>(rng() % 6);
    const int levels = 1 + static_cast<int>(rng() % 5);
    const int copies = 1 + static_cast<int>(rng() % 4);
    const PointRows rows = RandomPoints(n, dimension, levels, copies, rng);
    std::vector<bool> active(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) active[static_cast<size_t>(v)] = rng() % 5 != 0;
    TargetIndex index(rows, active);
    std::vector<bool> open = active;
    std::vector<RankedTarget> selected;
    for (int query = 0; query < 40; ++query) {
      if (rng() % 3 == 0) {
        const int v = static_cast<int>(rng() % static_cast<unsigned>(n));
        index.Close(v);
        open[static_cast<size_t>(v)] = false;
      }
      const int from = static_cast<int>(rng() % static_cast<unsigned>(n));
      std::vector<int> forbidden;
      for (int v = 0; v < n; ++v) {
        if (rng() % 9 == 0) forbidden.push_back(v);
      }
      // After nothing, after a target's own cost, or after a cost no target has.
      RankedTarget after{rows.Cost(from, static_cast<int>(rng() % static_cast<unsigned>(n))),
                         static_cast<int>(rng() % static_cast<unsigned>(n))};
      if (rng() % 4 == 0) after.cost += 0.25;
      const RankedTarget* after_ptr = rng() % 3 == 0 ? nullptr : &after;
      const size_t count = 1 + rng() % 8;
      const bool all = index.Select(from, after_ptr, count, forbidden, selected);
      const std::vector<RankedTarget> expected = AllAfter(rows, from, after_ptr, open, forbidden);
      const size_t want = std::min(count, expected.size());
      ASSERT_EQ(selected.size(), want) << "trial " << trial << " query " << query;
      for (size_t i = 0; i < want; ++i) {
        EXPECT_EQ(std::tie(selected[i].cost, selected[i].to),
                  std::tie(expected[i].cost, expected[i].to))
            << "trial " << trial << " query " << query << " target " << i;
      }
      if (expected.size() > count) {
        EXPECT_FALSE(all) << "trial " << trial << " query " << query;
      }
      (all ? exhausted : more) += 1;
    }
  }
  EXPECT_GT(exhausted, 100);
  EXPECT_GT(more, 100);
}

// Copies of a few points: one group per distinct point, one exact cost per group reached.
TEST(TargetIndex, CopiesOfAPointShareOneGroup) {
  std::mt19937 rng(4);
  const int distinct = 7, copies = 60;
  const PointRows rows = RandomPoints(distinct * copies, 5, 1000, copies, rng);
  const std::vector<bool> active(static_cast<size_t>(distinct * copies), true);
  TargetIndex index(rows, active);
  EXPECT_EQ(index.group_count(), distinct);
  std::vector<RankedTarget> selected;
  EXPECT_FALSE(index.Select(3, nullptr, 10, {}, selected));
  EXPECT_LE(index.costs_computed(), static_cast<size_t>(distinct));
  ASSERT_EQ(selected.size(), 10u);
  // The nearest point's copies, in ascending id.
  for (size_t i = 1; i < selected.size(); ++i) {
    EXPECT_EQ(selected[i].cost, selected[0].cost);
    EXPECT_EQ(selected[i].to, selected[i - 1].to + distinct);
  }
}

TEST(TargetIndex, NoActiveTargetGivesNothing) {
  std::mt19937 rng(8);
  const PointRows rows = RandomPoints(5, 2, 3, 1, rng);
  TargetIndex index(rows, std::vector<bool>(5, false));
  std::vector<RankedTarget> selected{{1.0, 2}};
  EXPECT_TRUE(index.Select(0, nullptr, 3, {}, selected));
  EXPECT_TRUE(selected.empty());
  index.Close(2);  // an inactive target: nothing to close
  EXPECT_EQ(index.group_count(), 0);
}

// CheapestEdges on points (the k-d tree) against CheapestEdges on the same costs' rows: the same
// candidates in the same order while sources are dropped at a full out-degree and targets closed
// at a full in-degree, as the capped pass of the motion graph does.
TEST(TargetIndex, CheapestEdgesOnPointsReadLikeRows) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 150);
    const int copies = 1 + static_cast<int>(rng() % 5);
    const PointRows points = RandomPoints(n, 1 + static_cast<int>(rng() % 8),
                                          2 + static_cast<int>(rng() % 6), copies, rng);
    const Eigen::MatrixXd costs = points.Matrix();
    const MatrixCostRows matrix(costs);
    std::vector<bool> active(static_cast<size_t>(n));
    std::vector<std::vector<int>> forbidden(static_cast<size_t>(n));
    for (int u = 0; u < n; ++u) {
      active[static_cast<size_t>(u)] = rng() % 7 != 0;
      for (int v = 0; v < n; ++v) {
        if (rng() % 11 == 0) forbidden[static_cast<size_t>(u)].push_back(v);
      }
    }
    const int max_degree = 1 + static_cast<int>(rng() % 4);
    const int chunk = 1 + static_cast<int>(rng() % 4);
    std::vector<std::vector<CandidateEdge>> read(2);
    for (int pass = 0; pass < 2; ++pass) {
      const CostRows& rows = pass == 0 ? static_cast<const CostRows&>(matrix) : points;
      CheapestEdges order(rows, active, forbidden, chunk, {});
      std::vector<int> out(static_cast<size_t>(n), 0), in(static_cast<size_t>(n), 0);
      CandidateEdge e;
      while (order.Next(e)) {
        read[static_cast<size_t>(pass)].push_back(e);
        if (++out[static_cast<size_t>(e.from)] >= max_degree) order.Drop(e.from);
        if (++in[static_cast<size_t>(e.to)] >= max_degree) order.CloseTarget(e.to);
      }
      EXPECT_TRUE(order.finite());
    }
    ExpectSameOrder(read[1], read[0], trial);
  }
}

// Without drops or closes, every candidate comes out in the order of the full sort.
TEST(TargetIndex, CheapestEdgesOnPointsHandOutTheFullSort) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    const PointRows points =
        RandomPoints(n, 1 + static_cast<int>(rng() % 4), 3, 1 + static_cast<int>(rng() % 3), rng);
    const std::vector<bool> active(static_cast<size_t>(n), true);
    std::vector<CandidateEdge> expected;
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) expected.push_back({points.Cost(u, v), u, v});
    }
    std::sort(expected.begin(), expected.end(), CheaperEdge);
    CheapestEdges order(points, active, {}, 1 + static_cast<int>(rng() % 3), {});
    std::vector<CandidateEdge> got;
    CandidateEdge e;
    while (order.Next(e)) got.push_back(e);
    ExpectSameOrder(got, expected, trial);
  }
}

}  // namespace choros
