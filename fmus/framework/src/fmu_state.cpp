#include "fmu_state.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace dualcap::fmu {
namespace {

// Header: magic[8], version u32, reserved u32, total size u64, GUID hash u64,
// internal-state size u64, variable count u64.
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8 + 8 + 8 + 8;
// Layer: mode u64, time, last successful time, start, tolerance, stop (f64), flags u64,
// last step status u64.
constexpr std::size_t kLayerSize = 8 * 8;

enum Flags : std::uint64_t {
  kTerminateRequested = 1U << 0,
  kOutputsStale = 1U << 1,
  kToleranceDefined = 1U << 2,
  kStopTimeDefined = 1U << 3,
};

class Writer {
 public:
  explicit Writer(std::byte* p) : p_(p) {}
  template <class T>
  void put(const T& v) {
    std::memcpy(p_, &v, sizeof v);
    p_ += sizeof v;
  }
  void put_bytes(const void* data, std::size_t n) {
    if (n != 0) std::memcpy(p_, data, n);
    p_ += n;
  }

 private:
  std::byte* p_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - pos_) throw std::invalid_argument("FMU state is truncated");
    if (n != 0) std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  void skip(std::size_t n) {
    if (n > bytes_.size() - pos_) throw std::invalid_argument("FMU state is truncated");
    pos_ += n;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
};

std::size_t value_size(const Variable& v) {
  switch (v.type) {
    case Type::real: return sizeof(double);
    case Type::integer: return sizeof(std::int32_t);
    case Type::boolean: return sizeof(std::uint8_t);
    case Type::string: return sizeof(std::uint64_t) + v.string->size();
  }
  return 0;
}

}  // namespace

std::size_t serialized_state_size(const Model& model) {
  std::size_t n = kHeaderSize + kLayerSize + model.internal_state().size();
  for (const Variable& v : model.variables()) n += value_size(v);
  return n;
}

void write_state(const Model& model, const LayerState& layer, std::uint64_t guid_hash,
                 std::vector<std::byte>& out) {
  const std::size_t size = serialized_state_size(model);
  out.resize(size);
  Writer w(out.data());
  w.put_bytes(kStateMagic.data(), kStateMagic.size());
  w.put(kStateFormatVersion);
  w.put(std::uint32_t{0});
  w.put(static_cast<std::uint64_t>(size));
  w.put(guid_hash);
  w.put(static_cast<std::uint64_t>(model.internal_state().size()));
  w.put(static_cast<std::uint64_t>(model.variables().size()));

  std::uint64_t flags = 0;
  if (layer.terminate_requested) flags |= kTerminateRequested;
  if (layer.outputs_stale) flags |= kOutputsStale;
  if (layer.experiment.tolerance_defined) flags |= kToleranceDefined;
  if (layer.experiment.stop_time_defined) flags |= kStopTimeDefined;
  w.put(static_cast<std::uint64_t>(layer.mode));
  w.put(layer.time);
  w.put(layer.last_successful_time);
  w.put(layer.experiment.start_time);
  w.put(layer.experiment.tolerance);
  w.put(layer.experiment.stop_time);
  w.put(flags);
  w.put(static_cast<std::uint64_t>(layer.last_step_status));

  for (const Variable& v : model.variables()) {
    switch (v.type) {
      case Type::real: w.put(*v.real); break;
      case Type::integer: w.put(static_cast<std::int32_t>(*v.integer)); break;
      case Type::boolean: w.put(static_cast<std::uint8_t>(*v.boolean ? 1 : 0)); break;
      case Type::string:
        w.put(static_cast<std::uint64_t>(v.string->size()));
        w.put_bytes(v.string->data(), v.string->size());
        break;
    }
  }
  const auto internal = model.internal_state();
  w.put_bytes(internal.data(), internal.size());
}

std::size_t check_state(const Model& model, std::uint64_t guid_hash, std::span<const std::byte> bytes) {
  Reader head(bytes);
  std::array<char, 8> magic{};
  head.take(magic.data(), magic.size());
  if (magic != kStateMagic) throw std::invalid_argument("not a dualcap FMU state (bad magic)");
  const auto version = head.get<std::uint32_t>();
  if (version != kStateFormatVersion) {
    throw std::invalid_argument("FMU state format version " + std::to_string(version) +
                                ", expected " + std::to_string(kStateFormatVersion));
  }
  head.skip(sizeof(std::uint32_t));
  const auto total = head.get<std::uint64_t>();
  // A longer buffer is accepted: some importers pass a terminating NUL (FMPy's
  // create_string_buffer adds one). A shorter one is a truncated state.
  if (total > bytes.size() || total < kHeaderSize + kLayerSize) {
    throw std::invalid_argument("FMU state declares " + std::to_string(total) + " bytes, buffer has " +
                                std::to_string(bytes.size()));
  }
  Reader r(bytes.first(static_cast<std::size_t>(total)));
  r.skip(8 + 4 + 4 + 8);
  if (r.get<std::uint64_t>() != guid_hash) {
    throw std::invalid_argument("FMU state belongs to another FMU (GUID differs)");
  }
  if (r.get<std::uint64_t>() != model.internal_state().size() ||
      r.get<std::uint64_t>() != model.variables().size()) {
    throw std::invalid_argument("FMU state layout differs from this FMU's");
  }
  const auto mode = r.get<std::uint64_t>();
  bool known_mode = false;
  for (ModeMask m = 1; m != 0 && m <= bit(Mode::error); m = static_cast<ModeMask>(m << 1)) {
    known_mode = known_mode || mode == m;
  }
  if (!known_mode) throw std::invalid_argument("FMU state has a bad mode");
  r.skip(kLayerSize - sizeof(std::uint64_t));
  for (const Variable& v : model.variables()) {
    if (v.type == Type::string) {
      r.skip(r.get<std::uint64_t>());
    } else {
      r.skip(value_size(v));
    }
  }
  r.skip(model.internal_state().size());
  if (r.remaining() != 0) throw std::invalid_argument("FMU state size does not match its content");
  return static_cast<std::size_t>(total);
}

LayerState read_state(Model& model, std::span<const std::byte> bytes) {
  Reader r(bytes);
  r.skip(kHeaderSize);
  LayerState layer;
  layer.mode = static_cast<Mode>(r.get<std::uint64_t>());
  layer.time = r.get<double>();
  layer.last_successful_time = r.get<double>();
  layer.experiment.start_time = r.get<double>();
  layer.experiment.tolerance = r.get<double>();
  layer.experiment.stop_time = r.get<double>();
  const auto flags = r.get<std::uint64_t>();
  layer.terminate_requested = (flags & kTerminateRequested) != 0;
  layer.outputs_stale = (flags & kOutputsStale) != 0;
  layer.experiment.tolerance_defined = (flags & kToleranceDefined) != 0;
  layer.experiment.stop_time_defined = (flags & kStopTimeDefined) != 0;
  layer.last_step_status = static_cast<fmi2Status>(r.get<std::uint64_t>());

  for (const Variable& v : model.variables()) {
    switch (v.type) {
      case Type::real: *v.real = r.get<double>(); break;
      case Type::integer: *v.integer = r.get<std::int32_t>(); break;
      case Type::boolean: *v.boolean = r.get<std::uint8_t>() != 0; break;
      case Type::string: {
        const auto n = r.get<std::uint64_t>();
        v.string->resize(n);
        r.take(v.string->data(), n);
        break;
      }
    }
  }
  const auto internal = model.internal_state();
  r.take(internal.data(), internal.size());
  return layer;
}

}  // namespace dualcap::fmu
