// The FMU state as bytes: a header (magic, format version, total size, hash of the GUID) and
// the layer's own state, every variable's value and the model's internal plain-data state.
// The same bytes serve fmi2GetFMUstate (kept in memory) and fmi2SerializeFMUstate (copied
// out), so serialization is byte-exact by construction; a buffer of another unit, another
// version or a truncated one is refused before anything is applied.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "call_rules.hpp"
#include "dualcap/fmi2/fmi2_types.h"
#include "dualcap/fmu/model.hpp"

namespace dualcap::fmu {

inline constexpr std::array<char, 8> kStateMagic{'D', 'U', 'A', 'L', 'C', 'A', 'P', 'S'};
inline constexpr std::uint32_t kStateFormatVersion = 1;

// What the layer itself keeps between calls.
struct LayerState {
  Mode mode = Mode::instantiated;
  double time = 0.0;
  double last_successful_time = 0.0;
  Experiment experiment;
  bool terminate_requested = false;
  bool outputs_stale = true;
  fmi2Status last_step_status = fmi2OK;
};

// An fmi2FMUstate handle points at one of these.
struct StateBlob {
  std::vector<std::byte> bytes;
};

std::size_t serialized_state_size(const Model& model);
void write_state(const Model& model, const LayerState& layer, std::uint64_t guid_hash,
                 std::vector<std::byte>& out);
// Throws std::invalid_argument saying what is wrong; applies nothing. Returns the state's size
// (bytes after it are padding an importer added, and are ignored).
std::size_t check_state(const Model& model, std::uint64_t guid_hash, std::span<const std::byte> bytes);
// Copies the values into the model's variables and internal state; only after check_state.
LayerState read_state(Model& model, std::span<const std::byte> bytes);

}  // namespace dualcap::fmu
