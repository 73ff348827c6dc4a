#include "core/graph/scc.h"

#include <algorithm>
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

}  // namespace choros
