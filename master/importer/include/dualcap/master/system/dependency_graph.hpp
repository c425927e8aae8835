// A directed graph of small integer nodes with Tarjan's strongly connected components: the
// tool behind the stepping order (which unit must step before which) and the algebraic-loop
// check (a cycle of direct input -> output dependencies through the connections).
#pragma once

#include <cstddef>
#include <vector>

namespace dualcap::master {

class DependencyGraph {
 public:
  explicit DependencyGraph(std::size_t nodes) : edges_(nodes) {}

  void add_edge(std::size_t from, std::size_t to);
  [[nodiscard]] std::size_t size() const noexcept { return edges_.size(); }
  [[nodiscard]] const std::vector<std::size_t>& successors(std::size_t node) const { return edges_[node]; }

  // Tarjan's algorithm (iterative: no recursion depth limit). The components come in
  // topological order: every edge goes from a component to itself or to a later one. Nodes
  // inside a component are in ascending order.
  [[nodiscard]] std::vector<std::vector<std::size_t>> strongly_connected_components() const;

  // Is `component` (one of the above) a cycle: more than one node, or a node with an edge to
  // itself?
  [[nodiscard]] bool is_cycle(const std::vector<std::size_t>& component) const;

  // One cycle through the nodes of a cyclic component, starting at its first node; the start
  // is not repeated at the end.
  [[nodiscard]] std::vector<std::size_t> cycle_in(const std::vector<std::size_t>& component) const;

 private:
  std::vector<std::vector<std::size_t>> edges_;
};

}  // namespace dualcap::master
