// Strongly connected components of a directed graph (iterative Tarjan, no recursion limits).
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

}  // namespace choros
