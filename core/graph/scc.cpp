#include "core/graph/scc.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace choros {

std::vector<int> StronglyConnectedComponents(const std::vector<std::vector<int>>& adjacency,
                                             const std::vector<bool>& active) {
  const int n = static_cast<int>(adjacency.size());
  auto is_active = [&](int v) { return active.empty() || active[v]; };
  std::vector<int> index(n, -1), low(n, 0), component(n, -1);
  std::vector<bool> on_stack(n, false);
  std::vector<int> stack;
  std::vector<std::pair<int, size_t>> call;  // (node, next edge position)
  int next_index = 0, next_component = 0;
  for (int root = 0; root < n; ++root) {
    if (!is_active(root) || index[root] >= 0) continue;
    call.push_back({root, 0});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [v, pos] = call.back();
      if (pos < adjacency[v].size()) {
        const int w = adjacency[v][pos++];
        if (!is_active(w)) continue;
        if (index[w] < 0) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const int done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] == index[done]) {
        int w = -1;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = next_component;
        } while (w != done);
        ++next_component;
      }
    }
  }
  return component;
}

int ComponentCount(const std::vector<int>& components) {
  int count = 0;
  for (int c : components) count = std::max(count, c + 1);
  return count;
}

IncrementalComponents::IncrementalComponents(const std::vector<std::vector<int>>& adjacency,
                                             const std::vector<bool>& active)
    : node_component_(StronglyConnectedComponents(adjacency, active)) {
  count_ = ComponentCount(node_component_);
  const auto size = static_cast<size_t>(count_);
  parent_.resize(size);
  order_.resize(size);
  out_.resize(size);
  in_.resize(size);
  forward_mark_.assign(size, 0);
  backward_mark_.assign(size, 0);
  for (int c = 0; c < count_; ++c) {
    parent_[static_cast<size_t>(c)] = c;
    // Tarjan finishes a component after every component it reaches: reversed ids are a
    // topological order (each edge goes to a higher position).
    order_[static_cast<size_t>(c)] = count_ - 1 - c;
  }
  for (size_t u = 0; u < adjacency.size(); ++u) {
    const int cu = node_component_[u];
    if (cu < 0) continue;
    for (int v : adjacency[u]) {
      const int cv = node_component_[static_cast<size_t>(v)];
      if (cv < 0 || cv == cu) continue;
      out_[static_cast<size_t>(cu)].push_back(cv);
      in_[static_cast<size_t>(cv)].push_back(cu);
    }
  }
}

int IncrementalComponents::Find(int c) {
  while (parent_[static_cast<size_t>(c)] != c) {
    const int grand = parent_[static_cast<size_t>(parent_[static_cast<size_t>(c)])];
    parent_[static_cast<size_t>(c)] = grand;
    c = grand;
  }
  return c;
}

bool IncrementalComponents::Same(int u, int v) {
  assert(node_component_[static_cast<size_t>(u)] >= 0);
  assert(node_component_[static_cast<size_t>(v)] >= 0);
  return Find(node_component_[static_cast<size_t>(u)]) ==
         Find(node_component_[static_cast<size_t>(v)]);
}

void IncrementalComponents::Search(int start, std::vector<std::vector<int>>& edges, bool forward,
                                   int bound, std::vector<int>& mark, std::vector<int>& found) {
  std::vector<int> stack{start};
  mark[static_cast<size_t>(start)] = stamp_;
  found.push_back(start);
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    for (int& next : edges[static_cast<size_t>(c)]) {
      next = Find(next);  // keeps the lists resolved as components merge
      const int position = order_[static_cast<size_t>(next)];
      if (next == c || mark[static_cast<size_t>(next)] == stamp_) continue;
      if (forward ? position > bound : position < bound) continue;
      mark[static_cast<size_t>(next)] = stamp_;
      found.push_back(next);
      stack.push_back(next);
    }
  }
}

void IncrementalComponents::AddEdge(int u, int v) {
  assert(node_component_[static_cast<size_t>(u)] >= 0);
  assert(node_component_[static_cast<size_t>(v)] >= 0);
  const int a = Find(node_component_[static_cast<size_t>(u)]);
  const int b = Find(node_component_[static_cast<size_t>(v)]);
  if (a == b) return;
  out_[static_cast<size_t>(a)].push_back(b);
  in_[static_cast<size_t>(b)].push_back(a);
  const int lower = order_[static_cast<size_t>(b)], upper = order_[static_cast<size_t>(a)];
  if (upper < lower) return;  // the order still holds
  // Every component on a path b ~> a lies between their positions. F: reachable from b up to a's
  // position; B: reaching a down to b's position. A cycle (a in F) is F and B's intersection.
  ++stamp_;
  std::vector<int> reached, reaching;
  Search(b, out_, true, upper, forward_mark_, reached);
  Search(a, in_, false, lower, backward_mark_, reaching);
  const bool cycle = forward_mark_[static_cast<size_t>(a)] == stamp_;
  auto in_cycle = [&](int c) {
    return cycle && forward_mark_[static_cast<size_t>(c)] == stamp_ &&
           backward_mark_[static_cast<size_t>(c)] == stamp_;
  };
  std::vector<int> positions;
  positions.reserve(reached.size() + reaching.size());
  for (int c : reaching) positions.push_back(order_[static_cast<size_t>(c)]);
  for (int c : reached) {
    if (!in_cycle(c)) positions.push_back(order_[static_cast<size_t>(c)]);
  }
  std::sort(positions.begin(), positions.end());
  const auto by_position = [&](int x, int y) {
    return order_[static_cast<size_t>(x)] < order_[static_cast<size_t>(y)];
  };
  std::vector<int> before, merged, after;
  for (int c : reaching) (in_cycle(c) ? merged : before).push_back(c);
  for (int c : reached) {
    if (!in_cycle(c)) after.push_back(c);
  }
  std::sort(before.begin(), before.end(), by_position);
  std::sort(after.begin(), after.end(), by_position);
  // What reaches a goes first, in its old order, then the contracted cycle, then what b reaches:
  // each keeps its relative order, the first group only moves down and the last only up, so the
  // edges to and from the components in between stay forward (Pearce and Kelly's argument).
  size_t next = 0;
  for (int c : before) order_[static_cast<size_t>(c)] = positions[next++];
  if (!merged.empty()) {
    const int root = merged.front();
    order_[static_cast<size_t>(root)] = positions[next];
    for (size_t i = 1; i < merged.size(); ++i) {
      const int c = merged[i];
      parent_[static_cast<size_t>(c)] = root;
      auto append = [&](std::vector<std::vector<int>>& lists) {
        std::vector<int>& from = lists[static_cast<size_t>(c)];
        std::vector<int>& to = lists[static_cast<size_t>(root)];
        to.insert(to.end(), from.begin(), from.end());
        std::vector<int>().swap(from);
      };
      append(out_);
      append(in_);
    }
    count_ -= static_cast<int>(merged.size()) - 1;
    for (std::vector<int>* list :
         {&out_[static_cast<size_t>(root)], &in_[static_cast<size_t>(root)]}) {
      for (int& c : *list) c = Find(c);
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
      std::erase(*list, root);
    }
  }
  next = positions.size() - after.size();
  for (int c : after) order_[static_cast<size_t>(c)] = positions[next++];
}

}  // namespace choros
