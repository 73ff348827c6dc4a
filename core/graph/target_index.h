// A source's cheapest targets when the transition cost is the Euclidean distance of two points
// (W(u, v) = |source point of u - target point of v|), found without reading every target.
//
// Targets with bit-identical points form one group (one exact cost per group and query: copies of
// a take cost one group, not one target each), and the groups sit in a k-d tree whose nodes hold
// the bounding box of their points. A query walks the tree best first: a node's box gives a lower
// bound of the distance of every point in it, so subtrees farther than the count-th best target
// found so far are never opened. Closed targets leave their group (a "next open" forest, so a scan
// skips them in amortised constant time) and their nodes (open counts, so closed subtrees are
// skipped). Memory: O(n + nodes * dimension), about 2 * dimension doubles per 4 to 8 groups.
#pragma once

#include <cstddef>
#include <vector>

namespace choros {

class CostRows;  // cheapest_edges.h

// One target of a source and its cost; ordered by (cost, to).
struct RankedTarget {
  double cost = 0.0;
  int to = 0;
};

[[nodiscard]] inline bool CheaperTarget(const RankedTarget& a, const RankedTarget& b) {
  return a.cost < b.cost || (!(b.cost < a.cost) && a.to < b.to);
}

class TargetIndex {
 public:
  // The targets v with active[v], at rows.TargetPoint(v) (rows.point_dimension() > 0
  // coordinates). `rows` is borrowed for the lifetime of this object.
  TargetIndex(const CostRows& rows, const std::vector<bool>& active);

  // No later Select returns `to` (an inactive or already closed target is ignored).
  void Close(int to);

  // Replaces `selected` with the `count` (>= 1) cheapest open targets of source `from` in
  // ascending (cost, to) order that come after `after` in that order (all targets when null) and
  // are not in `forbidden` (ascending). Costs are rows.Cost(from, v). Returns true when no other
  // such target exists, i.e. `selected` holds all of them.
  bool Select(int from, const RankedTarget* after, std::size_t count,
              const std::vector<int>& forbidden, std::vector<RankedTarget>& selected);

  // Exact costs computed by the queries so far (one per group reached), for tests and benchmarks.
  [[nodiscard]] std::size_t costs_computed() const { return costs_computed_; }
  [[nodiscard]] int group_count() const { return static_cast<int>(group_first_.size()); }

 private:
  struct Node {
    int first_group = 0, end_group = 0;  // the groups below, a range of the tree's group order
    int left = -1, right = -1;           // children; -1 in a leaf
    int parent = -1;
    int open = 0;  // open targets below
  };
  // An entry of the best-first queue: a node (by the lower bound of its box) or a group (by its
  // exact cost).
  struct Entry {
    double key = 0.0;
    int index = 0;
    bool group = false;
  };

  int Build(int first_group, int end_group, int parent);
  [[nodiscard]] double BoxBound(int node, const double* point) const;
  // The first open slot at or after `slot` in the member lists (a group's end slot is always open).
  int NextOpen(int slot);

  const CostRows& rows_;
  int dimension_ = 0;
  // Groups in tree order: group g's targets are members_[group_first_[g], group_end_[g])
  // ascending, followed by a sentinel slot (-1) at group_end_[g].
  std::vector<int> group_first_, group_end_;
  std::vector<int> group_open_;
  std::vector<int> group_leaf_;
  std::vector<const double*> group_point_;
  std::vector<int> members_;
  std::vector<int> next_open_;  // per slot: itself when open, else a later slot
  std::vector<int> slot_of_;    // per target: its slot, -1 when inactive
  std::vector<int> group_of_;   // per target: its group, -1 when inactive
  std::vector<Node> nodes_;
  std::vector<double> box_;  // per node: dimension lows then dimension highs
  std::vector<Entry> queue_;
  std::size_t costs_computed_ = 0;
};

}  // namespace choros
