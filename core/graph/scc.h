// Strongly connected components of a directed graph (iterative Tarjan, no recursion limits), and
// the same components kept up to date while edges are added.
#pragma once

#include <vector>

namespace choros {

// `adjacency[u]` lists the heads v of the edges u->v (nodes 0..n-1). Returns a component id per
// node, ids dense in [0, component_count). `active` (optional, same size) leaves inactive nodes
// out: they get id -1 and do not count.
std::vector<int> StronglyConnectedComponents(const std::vector<std::vector<int>>& adjacency,
                                             const std::vector<bool>& active = {});

// Number of distinct components in a StronglyConnectedComponents() result.
int ComponentCount(const std::vector<int>& components);

// The components of a graph that only gains edges, without recomputing them per edge: the
// condensation is kept in a topological order (Pearce and Kelly's dynamic topological sort); an
// edge that agrees with the order costs O(1), one against it searches only the components between
// its ends in that order and contracts the cycle it closes. After any sequence of AddEdge calls,
// Same() and count() answer exactly as StronglyConnectedComponents on the graph with those edges.
class IncrementalComponents {
 public:
  // The graph to start from, as for StronglyConnectedComponents.
  explicit IncrementalComponents(const std::vector<std::vector<int>>& adjacency,
                                 const std::vector<bool>& active = {});

  // Adds u->v; both must be active nodes.
  void AddEdge(int u, int v);
  // Whether active nodes u and v are in one component.
  [[nodiscard]] bool Same(int u, int v);
  [[nodiscard]] int count() const { return count_; }

 private:
  int Find(int c);
  // Components reachable from `start` along `edges` (resolved in place), marked with the current
  // stamp in `mark` and appended to `found`; `forward`: none above position `bound`, else none
  // below it.
  void Search(int start, std::vector<std::vector<int>>& edges, bool forward, int bound,
              std::vector<int>& mark, std::vector<int>& found);

  std::vector<int> node_component_;         // per node: its component at construction (-1 inactive)
  std::vector<int> parent_;                 // union-find over those components
  std::vector<int> order_;                  // topological position of each live component
  std::vector<std::vector<int>> out_, in_;  // condensation edges (heads/tails resolved by Find)
  std::vector<int> forward_mark_, backward_mark_;
  int stamp_ = 0;
  int count_ = 0;
};

}  // namespace choros
