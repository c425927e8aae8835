// The order in which the units of a system step, derived from the couplings and each FMU's
// ModelStructure, and the order in which couplings are propagated during initialization.
//
// Sample and hold (docs/MODEL.md §6): under FMI 2.0 a unit whose output depends directly on
// an input computes that output in fmi2DoStep from the inputs set before the step and holds it
// (get-after-set without a step is forbidden outside initialization mode). Its consumers must
// therefore step after it. An output that depends on no input (a state) is valid at t_n before
// the unit steps, so it imposes no order. Hence:
//
//  1. Algebraic loops. Variable graph: an edge from each coupled output to the input it drives,
//     and inside each unit from an input to every output that depends on it. A cycle (a
//     strongly connected component, Tarjan) is a loop of direct dependencies that no order can
//     resolve: it is refused and named, e.g. "a.y -> b.u -> b.z -> a.u -> a.y".
//  2. Stepping (Gauss-Seidel). Unit graph: P -> C when C reads an output of P that depends
//     directly on P's inputs (P's step produces it). The units step in a topological order of
//     its strongly connected components; among units that are free to go, those with a direct
//     feedthrough go first (so that they sample the state units' outputs at t_n), then by their
//     order in the .ssd. Inside a component of several units (units that read each other's
//     direct outputs without an algebraic loop) the .ssd order decides, and the coupling that
//     runs backwards sees the previous step's value: listed in `lagging`.
//
//  For the capture system: the plant's outputs depend on no input, so it constrains nobody;
//  the contact's wrenches and flags depend on its inputs, so contact -> controller (flags) and
//  contact -> plant (wrenches); the controller's torques depend on its inputs, so
//  controller -> plant. The only order is contact, controller, plant: contact and controller
//  sample the plant's outputs at t_n, and the plant steps last with their outputs held.
//
//  3. Initialization. In initialization mode get-after-set is allowed: every variable-graph
//     node is visited in topological order, setting an input from its source, reading an
//     output after the inputs it depends on are set.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/system/coupling.hpp"

namespace dualcap::master {

struct InitializationStep {
  enum class Action { SetInput, ReadOutput };
  Action action = Action::ReadOutput;
  std::size_t component = 0;
  std::size_t variable = 0;
  std::size_t coupling = 0;  // SetInput: the coupling that drives the input
};

struct SteppingOrder {
  std::vector<std::size_t> gauss_seidel;           // component indices, first to step first
  std::vector<InitializationStep> initialization;  // component-to-component couplings only
  std::vector<std::size_t> lagging;                // couplings that see the previous step's value
};

// Throws LoadError "<source>:<line>: algebraic loop ..." naming the cycle, with the line of
// one of its connections.
[[nodiscard]] SteppingOrder derive_stepping_order(std::span<const SystemComponent> components,
                                                  std::span<const Coupling> couplings, std::string_view source);

// Does output `variable` of `model` depend directly on an input (absent dependencies: on all
// knowns, so on every input)?
[[nodiscard]] bool depends_on_inputs(const model::ModelDescription& model, std::size_t variable);
// Does output `output` depend directly on input `input`?
[[nodiscard]] bool depends_on(const model::ModelDescription& model, std::size_t output, std::size_t input);
[[nodiscard]] bool has_direct_feedthrough(const model::ModelDescription& model);

}  // namespace dualcap::master
