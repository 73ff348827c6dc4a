#include "core/graph/target_index.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>

#include "core/graph/cheapest_edges.h"

namespace choros {
namespace {

// Groups per leaf (8 to 16 after the median splits): a query reads most near-copies of a pattern
// anyway, and a box bound costs about as much as an exact cost.
constexpr int kLeafGroups = 16;

// The box bounds are shrunk by far more than their rounding (a sum of d squares moves by about d
// ulps), so they stay below the exact costs however either is rounded.
constexpr double kShrink = 1.0 - 1e-9;

}  // namespace

TargetIndex::TargetIndex(const CostRows& rows, const std::vector<bool>& active)
    : rows_(rows), dimension_(rows.point_dimension()) {
  const int n = rows.size();
  slot_of_.assign(static_cast<std::size_t>(n), -1);
  group_of_.assign(static_cast<std::size_t>(n), -1);
  // Targets ordered by their points' bits, then by id: bit-identical points are adjacent.
  std::vector<int> targets;
  for (int v = 0; v < n; ++v) {
    if (active[static_cast<std::size_t>(v)]) targets.push_back(v);
  }
  const auto bits_less = [&](int a, int b) {
    const double* pa = rows.TargetPoint(a);
    const double* pb = rows.TargetPoint(b);
    for (int i = 0; i < dimension_; ++i) {
      const auto x = std::bit_cast<std::uint64_t>(pa[i]);
      const auto y = std::bit_cast<std::uint64_t>(pb[i]);
      if (x != y) return x < y;
    }
    return a < b;
  };
  std::sort(targets.begin(), targets.end(), bits_less);
  const auto same_bits = [&](int a, int b) {
    const double* pa = rows.TargetPoint(a);
    const double* pb = rows.TargetPoint(b);
    for (int i = 0; i < dimension_; ++i) {
      if (std::bit_cast<std::uint64_t>(pa[i]) != std::bit_cast<std::uint64_t>(pb[i])) return false;
    }
    return true;
  };
  // Groups in sorted order first: [start[g], start[g + 1]) of `targets`.
  std::vector<int> start;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i == 0 || !same_bits(targets[i - 1], targets[i])) start.push_back(static_cast<int>(i));
  }
  const int groups = static_cast<int>(start.size());
  start.push_back(static_cast<int>(targets.size()));
  group_point_.resize(static_cast<std::size_t>(groups));
  group_open_.resize(static_cast<std::size_t>(groups));
  for (int g = 0; g < groups; ++g) {
    group_point_[static_cast<std::size_t>(g)] = rows.TargetPoint(targets[start[g]]);
    group_open_[static_cast<std::size_t>(g)] = start[g + 1] - start[g];
  }
  if (groups == 0) return;
  // The tree permutes the groups; until the member lists are laid out, group_first_ holds each
  // group's index in the sorted order.
  group_first_.resize(static_cast<std::size_t>(groups));
  std::iota(group_first_.begin(), group_first_.end(), 0);  // for now: each group's sorted index
  group_leaf_.assign(static_cast<std::size_t>(groups), -1);
  Build(0, groups, -1);
  // Member lists in tree order, each followed by its sentinel slot.
  const std::vector<int> sorted_of = group_first_;
  group_end_.resize(static_cast<std::size_t>(groups));
  members_.reserve(targets.size() + static_cast<std::size_t>(groups));
  for (int g = 0; g < groups; ++g) {
    const int s = sorted_of[static_cast<std::size_t>(g)];
    group_first_[static_cast<std::size_t>(g)] = static_cast<int>(members_.size());
    for (int i = start[s]; i < start[s + 1]; ++i) {
      const int v = targets[static_cast<std::size_t>(i)];
      slot_of_[static_cast<std::size_t>(v)] = static_cast<int>(members_.size());
      group_of_[static_cast<std::size_t>(v)] = g;
      members_.push_back(v);
    }
    group_end_[static_cast<std::size_t>(g)] = static_cast<int>(members_.size());
    members_.push_back(-1);
  }
  next_open_.resize(members_.size());
  std::iota(next_open_.begin(), next_open_.end(), 0);
}

int TargetIndex::Build(int first_group, int end_group, int parent) {
  const int node = static_cast<int>(nodes_.size());
  nodes_.push_back({first_group, end_group, -1, -1, parent, 0});
  const std::size_t d = static_cast<std::size_t>(dimension_);
  box_.resize(box_.size() + 2 * d);
  double* low = &box_[static_cast<std::size_t>(node) * 2 * d];
  double* high = low + d;
  std::fill(low, low + d, std::numeric_limits<double>::infinity());
  std::fill(high, high + d, -std::numeric_limits<double>::infinity());
  int open = 0;
  for (int g = first_group; g < end_group; ++g) {
    const double* p = group_point_[static_cast<std::size_t>(g)];
    for (std::size_t i = 0; i < d; ++i) {
      low[i] = std::min(low[i], p[i]);
      high[i] = std::max(high[i], p[i]);
    }
    open += group_open_[static_cast<std::size_t>(g)];
  }
  nodes_[static_cast<std::size_t>(node)].open = open;
  std::size_t split = 0;
  for (std::size_t i = 1; i < d; ++i) {
    if (high[i] - low[i] > high[split] - low[split]) split = i;
  }
  // Leaves: few groups, or points that differ in their bits only (e.g. 0 and -0).
  if (end_group - first_group <= kLeafGroups || !(high[split] > low[split])) {
    for (int g = first_group; g < end_group; ++g) group_leaf_[static_cast<std::size_t>(g)] = node;
    return node;
  }
  // Median split on the widest coordinate; the groups' arrays are permuted together.
  const int middle = first_group + (end_group - first_group) / 2;
  std::vector<int> order(static_cast<std::size_t>(end_group - first_group));
  std::iota(order.begin(), order.end(), first_group);
  std::nth_element(order.begin(), order.begin() + (middle - first_group), order.end(),
                   [&](int a, int b) {
                     const double x = group_point_[static_cast<std::size_t>(a)][split];
                     const double y = group_point_[static_cast<std::size_t>(b)][split];
                     return x < y || (!(y < x) && a < b);
                   });
  const auto permute = [&](auto& values) {
    std::vector<std::decay_t<decltype(values[0])>> copy;
    copy.reserve(order.size());
    for (int g : order) copy.push_back(values[static_cast<std::size_t>(g)]);
    std::copy(copy.begin(), copy.end(), values.begin() + first_group);
  };
  permute(group_point_);
  permute(group_open_);
  permute(group_first_);
  const int left = Build(first_group, middle, node);
  const int right = Build(middle, end_group, node);
  nodes_[static_cast<std::size_t>(node)].left = left;
  nodes_[static_cast<std::size_t>(node)].right = right;
  return node;
}

double TargetIndex::BoxBound(int node, const double* point) const {
  const std::size_t d = static_cast<std::size_t>(dimension_);
  const double* low = &box_[static_cast<std::size_t>(node) * 2 * d];
  const double* high = low + d;
  // Four partial sums, so the additions need not wait on each other (any order is a lower bound).
  double sums[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < d; ++i) {
    const double gap = std::max({0.0, low[i] - point[i], point[i] - high[i]});
    sums[i % 4] += gap * gap;
  }
  return std::sqrt((sums[0] + sums[1]) + (sums[2] + sums[3])) * kShrink;
}

int TargetIndex::NextOpen(int slot) {
  while (next_open_[static_cast<std::size_t>(slot)] != slot) {
    const int next = next_open_[static_cast<std::size_t>(slot)];
    next_open_[static_cast<std::size_t>(slot)] = next_open_[static_cast<std::size_t>(next)];
    slot = next;
  }
  return slot;
}

void TargetIndex::Close(int to) {
  const int slot = slot_of_[static_cast<std::size_t>(to)];
  if (slot < 0 || next_open_[static_cast<std::size_t>(slot)] != slot) return;
  next_open_[static_cast<std::size_t>(slot)] = slot + 1;
  const int g = group_of_[static_cast<std::size_t>(to)];
  --group_open_[static_cast<std::size_t>(g)];
  for (int node = group_leaf_[static_cast<std::size_t>(g)]; node >= 0;
       node = nodes_[static_cast<std::size_t>(node)].parent) {
    --nodes_[static_cast<std::size_t>(node)].open;
  }
}

bool TargetIndex::Select(int from, const RankedTarget* after, std::size_t count,
                         const std::vector<int>& forbidden, std::vector<RankedTarget>& selected) {
  selected.clear();
  queue_.clear();
  if (nodes_.empty() || nodes_[0].open == 0) return true;
  count = std::max<std::size_t>(count, 1);
  const double* point = rows_.SourcePoint(from);
  const auto cheaper = [](const RankedTarget& a, const RankedTarget& b) {
    return CheaperTarget(a, b);
  };
  // `queue_` is a min-heap on the key; `selected` a max-heap of the best `count` so far.
  const auto later = [](const Entry& a, const Entry& b) { return b.key < a.key; };
  const auto push = [&](const Entry& entry) {
    queue_.push_back(entry);
    std::push_heap(queue_.begin(), queue_.end(), later);
  };
  push({BoxBound(0, point), 0, false});
  std::size_t beyond_after = 0;  // targets after `after` seen so far
  bool cut = false;              // a group's scan stopped before its end
  while (!queue_.empty()) {
    const Entry top = queue_.front();
    // Everything left costs at least `top.key`: beyond the count-th best, it cannot enter.
    if (selected.size() == count && selected.front().cost < top.key) break;
    std::pop_heap(queue_.begin(), queue_.end(), later);
    queue_.pop_back();
    if (!top.group) {
      const Node& node = nodes_[static_cast<std::size_t>(top.index)];
      if (node.open == 0) continue;
      if (node.left >= 0) {
        for (int child : {node.left, node.right}) {
          if (nodes_[static_cast<std::size_t>(child)].open > 0) {
            push({BoxBound(child, point), child, false});
          }
        }
        continue;
      }
      for (int g = node.first_group; g < node.end_group; ++g) {
        if (group_open_[static_cast<std::size_t>(g)] == 0) continue;
        const int member = members_[static_cast<std::size_t>(group_first_[g])];
        const double cost = rows_.Cost(from, member);
        ++costs_computed_;
        if (after != nullptr && cost < after->cost) continue;  // every member comes before it
        push({cost, g, true});
      }
      continue;
    }
    // A group: its open members in ascending id, all at cost `top.key`.
    const int g = top.index;
    const int first = group_first_[static_cast<std::size_t>(g)];
    int slot = first;
    if (after != nullptr && !(after->cost < top.key)) {
      // Same cost as `after`: only the members with a larger id come after it.
      const auto begin = members_.begin() + first;
      const auto end = members_.begin() + group_end_[static_cast<std::size_t>(g)];
      slot = first + static_cast<int>(std::upper_bound(begin, end, after->to) - begin);
    }
    for (slot = NextOpen(slot); members_[static_cast<std::size_t>(slot)] >= 0;
         slot = NextOpen(slot + 1)) {
      const int v = members_[static_cast<std::size_t>(slot)];
      if (std::binary_search(forbidden.begin(), forbidden.end(), v)) continue;
      const RankedTarget target{top.key, v};
      ++beyond_after;
      if (selected.size() < count) {
        selected.push_back(target);
        std::push_heap(selected.begin(), selected.end(), cheaper);
      } else if (CheaperTarget(target, selected.front())) {
        std::pop_heap(selected.begin(), selected.end(), cheaper);
        selected.back() = target;
        std::push_heap(selected.begin(), selected.end(), cheaper);
      } else {
        cut = true;  // the later members have larger ids at the same cost
        break;
      }
    }
  }
  std::sort_heap(selected.begin(), selected.end(), cheaper);
  return queue_.empty() && !cut && beyond_after <= count;
}

}  // namespace choros
