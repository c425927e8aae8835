#include "dualcap/master/system/stepping_order.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/system/dependency_graph.hpp"

namespace dualcap::master {
namespace {

using model::Causality;

const model::Unknown* output_entry(const model::ModelDescription& model, std::size_t variable) {
  for (const auto& unknown : model.model_structure.outputs) {
    if (unknown.variable == variable) return &unknown;
  }
  return nullptr;
}

bool is_input(const model::ModelDescription& model, std::size_t variable) {
  return model.variables[variable].causality == Causality::Input;
}

}  // namespace

bool depends_on(const model::ModelDescription& model, std::size_t output, std::size_t input) {
  const auto* unknown = output_entry(model, output);
  if (unknown == nullptr || !is_input(model, input)) return false;
  if (!unknown->dependencies) return true;  // "may depend on all knowns"
  const auto& deps = *unknown->dependencies;
  return std::find(deps.begin(), deps.end(), input) != deps.end();
}

bool depends_on_inputs(const model::ModelDescription& model, std::size_t variable) {
  const auto* unknown = output_entry(model, variable);
  if (unknown == nullptr) return false;
  if (!unknown->dependencies) {
    return std::any_of(model.variables.begin(), model.variables.end(),
                       [](const model::ScalarVariable& v) { return v.causality == Causality::Input; });
  }
  return std::any_of(unknown->dependencies->begin(), unknown->dependencies->end(),
                     [&](std::size_t known) { return is_input(model, known); });
}

bool has_direct_feedthrough(const model::ModelDescription& model) {
  return std::any_of(model.model_structure.outputs.begin(), model.model_structure.outputs.end(),
                     [&](const model::Unknown& unknown) { return depends_on_inputs(model, unknown.variable); });
}

SteppingOrder derive_stepping_order(std::span<const SystemComponent> components, std::span<const Coupling> couplings,
                                    std::string_view source) {
  SteppingOrder order;

  // ---- 1. the variable graph: coupled outputs and the inputs they drive
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> node_of;
  std::vector<std::pair<std::size_t, std::size_t>> variable_of;  // node -> (component, variable)
  std::vector<std::size_t> driver;                                // input node -> coupling
  auto node = [&](std::size_t component, std::size_t variable) {
    const auto [it, added] = node_of.try_emplace({component, variable}, variable_of.size());
    if (added) {
      variable_of.emplace_back(component, variable);
      driver.push_back(0);
    }
    return it->second;
  };
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> coupling_of_edge;
  for (std::size_t k = 0; k < couplings.size(); ++k) {
    const auto& c = couplings[k];
    if (c.from.is_system() || c.to.is_system()) continue;  // constants and exposed outputs: no order
    const std::size_t from = node(c.from.component, c.from.index);
    const std::size_t to = node(c.to.component, c.to.index);
    driver[to] = k;
    edges.emplace_back(from, to);
    coupling_of_edge[{from, to}] = k;
  }
  const std::size_t coupled = variable_of.size();
  for (std::size_t a = 0; a < coupled; ++a) {
    for (std::size_t b = 0; b < coupled; ++b) {
      const auto [ca, va] = variable_of[a];
      const auto [cb, vb] = variable_of[b];
      if (ca == cb && depends_on(components[ca].model(), vb, va)) edges.emplace_back(a, b);
    }
  }
  DependencyGraph variables(coupled);
  for (const auto& [from, to] : edges) variables.add_edge(from, to);

  auto name = [&](std::size_t n) {
    const auto [c, v] = variable_of[n];
    return components[c].name + "." + components[c].model().variables[v].name;
  };
  const auto sccs = variables.strongly_connected_components();
  for (const auto& scc : sccs) {
    if (!variables.is_cycle(scc)) continue;
    const auto cycle = variables.cycle_in(scc);
    std::string path;
    int line = 0;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      path += name(cycle[i]) + " -> ";
      const auto it = coupling_of_edge.find({cycle[i], cycle[(i + 1) % cycle.size()]});
      if (it != coupling_of_edge.end() && line == 0) line = couplings[it->second].line;
    }
    path += name(cycle.front());
    throw LoadError(std::string(source) + ":" + std::to_string(line) +
                    ": algebraic loop (a cycle of direct dependencies, which no stepping order can resolve): " + path +
                    ". Break it with a unit whose output does not depend directly on its input");
  }
  // Acyclic: the components are single nodes in topological order.
  for (const auto& scc : sccs) {
    const std::size_t n = scc.front();
    const auto [c, v] = variable_of[n];
    const bool input = is_input(components[c].model(), v);
    order.initialization.push_back({input ? InitializationStep::Action::SetInput : InitializationStep::Action::ReadOutput,
                                    c, v, input ? driver[n] : 0});
  }

  // ---- 2. the unit graph: P -> C when C reads a direct-feedthrough output of P
  DependencyGraph units(components.size());
  for (const auto& c : couplings) {
    if (c.from.is_system() || c.to.is_system() || c.from.component == c.to.component) continue;
    if (depends_on_inputs(components[c.from.component].model(), c.from.index)) {
      units.add_edge(c.from.component, c.to.component);
    }
  }
  const auto groups = units.strongly_connected_components();
  std::vector<std::size_t> group_of(components.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const std::size_t u : groups[g]) group_of[u] = g;
  }
  std::vector<std::size_t> waiting(groups.size(), 0);  // unfinished predecessor groups
  std::vector<std::vector<std::size_t>> next(groups.size());
  for (std::size_t u = 0; u < components.size(); ++u) {
    for (const std::size_t w : units.successors(u)) {
      const std::size_t from = group_of[u], to = group_of[w];
      if (from == to || std::find(next[from].begin(), next[from].end(), to) != next[from].end()) continue;
      next[from].push_back(to);
      ++waiting[to];
    }
  }
  auto feedthrough = [&](std::size_t g) {
    return std::any_of(groups[g].begin(), groups[g].end(),
                       [&](std::size_t u) { return components[u].direct_feedthrough; });
  };
  std::vector<bool> done(groups.size(), false);
  for (std::size_t emitted = 0; emitted < groups.size(); ++emitted) {
    std::size_t best = groups.size();
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (done[g] || waiting[g] != 0) continue;
      // Feedthrough first, then the .ssd order (groups[g].front() is the group's first unit).
      if (best == groups.size() || std::pair(!feedthrough(g), groups[g].front()) <
                                       std::pair(!feedthrough(best), groups[best].front())) {
        best = g;
      }
    }
    done[best] = true;
    for (const std::size_t u : groups[best]) order.gauss_seidel.push_back(u);
    for (const std::size_t g : next[best]) --waiting[g];
  }
  std::vector<std::size_t> position(components.size());
  for (std::size_t i = 0; i < order.gauss_seidel.size(); ++i) position[order.gauss_seidel[i]] = i;
  for (std::size_t k = 0; k < couplings.size(); ++k) {
    const auto& c = couplings[k];
    if (c.from.is_system() || c.to.is_system() || c.from.component == c.to.component) continue;
    if (depends_on_inputs(components[c.from.component].model(), c.from.index) &&
        position[c.from.component] > position[c.to.component]) {
      order.lagging.push_back(k);
    }
  }
  return order;
}

}  // namespace dualcap::master
