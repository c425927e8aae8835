#include "dualcap/master/system/dependency_graph.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace dualcap::master {

void DependencyGraph::add_edge(std::size_t from, std::size_t to) {
  if (from >= edges_.size() || to >= edges_.size()) {
    throw std::out_of_range("DependencyGraph::add_edge: node out of range (" + std::to_string(from) + " -> " +
                            std::to_string(to) + ", " + std::to_string(edges_.size()) + " nodes)");
  }
  auto& out = edges_[from];
  if (std::find(out.begin(), out.end(), to) == out.end()) out.push_back(to);
}

std::vector<std::vector<std::size_t>> DependencyGraph::strongly_connected_components() const {
  constexpr std::size_t kUnvisited = std::numeric_limits<std::size_t>::max();
  const std::size_t n = edges_.size();
  std::vector<std::size_t> index(n, kUnvisited), low(n, 0);
  std::vector<bool> on_stack(n, false);
  std::vector<std::size_t> stack;
  std::vector<std::vector<std::size_t>> components;  // Tarjan emits them in reverse topological order
  std::size_t counter = 0;

  struct Frame {
    std::size_t node;
    std::size_t next_edge;
  };
  std::vector<Frame> call;
  for (std::size_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    call.push_back({root, 0});
    index[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      Frame& frame = call.back();
      const std::size_t v = frame.node;
      if (frame.next_edge < edges_[v].size()) {
        const std::size_t w = edges_[v][frame.next_edge++];
        if (index[w] == kUnvisited) {
          index[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = true;
          call.push_back({w, 0});  // invalidates `frame`; the loop re-reads call.back()
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        std::vector<std::size_t> component;
        std::size_t w = 0;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component.push_back(w);
        } while (w != v);
        std::sort(component.begin(), component.end());
        components.push_back(std::move(component));
      }
      call.pop_back();
      if (!call.empty()) {
        const std::size_t parent = call.back().node;
        low[parent] = std::min(low[parent], low[v]);
      }
    }
  }
  std::reverse(components.begin(), components.end());
  return components;
}

bool DependencyGraph::is_cycle(const std::vector<std::size_t>& component) const {
  if (component.size() > 1) return true;
  if (component.empty()) return false;
  const auto& out = edges_[component.front()];
  return std::find(out.begin(), out.end(), component.front()) != out.end();
}

std::vector<std::size_t> DependencyGraph::cycle_in(const std::vector<std::size_t>& component) const {
  if (!is_cycle(component)) return {};
  const std::size_t start = component.front();
  auto inside = [&](std::size_t node) { return std::binary_search(component.begin(), component.end(), node); };
  // Breadth-first search from the start back to it, inside the component: the shortest cycle
  // through the start, which is the easiest to read in a message.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> parent(edges_.size(), kNone);
  std::vector<std::size_t> queue{start};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    for (const std::size_t w : edges_[v]) {
      if (!inside(w)) continue;
      if (w == start) {
        std::vector<std::size_t> cycle;
        for (std::size_t x = v; x != kNone; x = x == start ? kNone : parent[x]) cycle.push_back(x);
        std::reverse(cycle.begin(), cycle.end());
        return cycle;
      }
      if (parent[w] == kNone && w != start) {
        parent[w] = v;
        queue.push_back(w);
      }
    }
  }
  return {start};  // unreachable for a strongly connected component
}

}  // namespace dualcap::master
