// Tarjan's strongly connected components against an independent computation (mutual
// reachability by Floyd-Warshall closure) on random graphs, the topological order of the
// components, and the cycles it reports.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "dualcap/master/system/dependency_graph.hpp"

namespace dualcap::master {
namespace {

std::vector<std::vector<bool>> closure(const DependencyGraph& graph) {
  const std::size_t n = graph.size();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (std::size_t v = 0; v < n; ++v) {
    for (const std::size_t w : graph.successors(v)) reach[v][w] = true;
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (reach[i][k] && reach[k][j]) reach[i][j] = true;
      }
    }
  }
  return reach;
}

TEST(DependencyGraph, ComponentsAreTheMutuallyReachableSetsInTopologicalOrder) {
  std::mt19937 random(20240611);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + random() % 14;
    DependencyGraph graph(n);
    const std::size_t edges = random() % (2 * n + 1);
    for (std::size_t e = 0; e < edges; ++e) graph.add_edge(random() % n, random() % n);
    const auto reach = closure(graph);
    const auto components = graph.strongly_connected_components();

    std::vector<std::size_t> component_of(n, n);
    std::size_t covered = 0;
    for (std::size_t c = 0; c < components.size(); ++c) {
      for (const std::size_t v : components[c]) {
        ASSERT_EQ(component_of[v], n) << "node " << v << " in two components";
        component_of[v] = c;
        ++covered;
      }
    }
    ASSERT_EQ(covered, n);
    for (std::size_t u = 0; u < n; ++u) {
      for (std::size_t v = 0; v < n; ++v) {
        const bool together = u == v || (reach[u][v] && reach[v][u]);
        EXPECT_EQ(component_of[u] == component_of[v], together) << "trial " << trial << ": " << u << ", " << v;
      }
      for (const std::size_t w : graph.successors(u)) {
        EXPECT_LE(component_of[u], component_of[w]) << "edge " << u << " -> " << w << " goes backwards";
      }
    }
    for (const auto& component : components) {
      const bool cyclic = component.size() > 1 || reach[component.front()][component.front()];
      EXPECT_EQ(graph.is_cycle(component), cyclic);
      if (!cyclic) continue;
      const auto cycle = graph.cycle_in(component);
      ASSERT_FALSE(cycle.empty());
      EXPECT_EQ(cycle.front(), component.front());
      for (std::size_t i = 0; i < cycle.size(); ++i) {
        const auto& out = graph.successors(cycle[i]);
        const std::size_t next = cycle[(i + 1) % cycle.size()];
        EXPECT_NE(std::find(out.begin(), out.end(), next), out.end()) << cycle[i] << " -> " << next << " is no edge";
      }
    }
  }
}

TEST(DependencyGraph, ShortestCycleThroughTheFirstNode) {
  // 0 -> 1 -> 2 -> 3 -> 0 and the chord 1 -> 3: the shortest cycle through 0 is 0 1 3.
  DependencyGraph graph(4);
  graph.add_edge(0, 1);
  graph.add_edge(1, 2);
  graph.add_edge(2, 3);
  graph.add_edge(3, 0);
  graph.add_edge(1, 3);
  const auto components = graph.strongly_connected_components();
  ASSERT_EQ(components.size(), 1u);
  EXPECT_EQ(graph.cycle_in(components.front()), (std::vector<std::size_t>{0, 1, 3}));
}

TEST(DependencyGraph, SelfLoopIsACycleAndAChainIsNot) {
  DependencyGraph graph(3);
  graph.add_edge(2, 1);
  graph.add_edge(1, 0);
  graph.add_edge(1, 1);
  const auto components = graph.strongly_connected_components();
  ASSERT_EQ(components.size(), 3u);
  EXPECT_EQ(components[0], std::vector<std::size_t>{2});
  EXPECT_EQ(components[1], std::vector<std::size_t>{1});
  EXPECT_EQ(components[2], std::vector<std::size_t>{0});
  EXPECT_FALSE(graph.is_cycle(components[0]));
  EXPECT_TRUE(graph.is_cycle(components[1]));
  EXPECT_EQ(graph.cycle_in(components[1]), std::vector<std::size_t>{1});
  EXPECT_THROW(graph.add_edge(0, 3), std::out_of_range);
}

}  // namespace
}  // namespace dualcap::master
