// FMU-state checks shared by the layer and the unit suites: a scripted run, and the round
// trips (get/set, serialize/deserialize) that must reproduce it bit for bit.
#pragma once

#include <cstring>
#include <functional>
#include <vector>

#include "importer.hpp"

namespace dualcap::test {

// Sets the inputs of step k (called before each fmi2DoStep).
using InputScript = std::function<void(Slave&, int k)>;

// Every output after every step, as raw doubles.
using Trajectory = std::vector<std::vector<double>>;

inline Trajectory run_steps(Slave& s, const InputScript& script, int first, int count, double h) {
  Trajectory out;
  for (int k = first; k < first + count; ++k) {
    script(s, k);
    if (s.step(k * h, h) != fmi2OK) throw std::runtime_error("fmi2DoStep failed at step " + std::to_string(k));
    out.push_back(s.outputs());
  }
  return out;
}

// Bit-identical, not merely equal: -0.0 vs 0.0 and NaN payloads count.
inline bool bit_identical(const Trajectory& a, const Trajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    if (!a[i].empty() && std::memcmp(a[i].data(), b[i].data(), a[i].size() * sizeof(double)) != 0) return false;
  }
  return true;
}

inline std::vector<char> serialize(Slave& s, fmi2FMUstate state) {
  std::size_t size = 0;
  if (s.lib().SerializedFMUstateSize(s.component(), state, &size) != fmi2OK) throw std::runtime_error("size");
  std::vector<char> bytes(size);
  if (s.lib().SerializeFMUstate(s.component(), state, bytes.data(), size) != fmi2OK) throw std::runtime_error("serialize");
  return bytes;
}

}  // namespace dualcap::test
