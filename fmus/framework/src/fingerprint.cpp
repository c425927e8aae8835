#include "dualcap/fmu/fingerprint.hpp"

#include <charconv>
#include <cstdio>

#include "dualcap/fmu/model.hpp"

namespace dualcap::fmu {

std::uint64_t fnv1a64(std::string_view text, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string format_real(double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

namespace {

void field(std::string& out, std::string_view key, std::string_view value) {
  out.append(key).append("=").append(value).append(";");
}

}  // namespace

std::string canonical_description(const Model& model) {
  std::string out;
  const ModelInfo& info = model.info();
  out.append("fmiVersion=2.0;");
  field(out, "modelName", info.model_name);
  field(out, "modelIdentifier", info.model_identifier);
  field(out, "description", info.description);
  field(out, "author", info.author);
  field(out, "version", info.version);
  const Capabilities& c = kCapabilities;
  field(out, "caps",
        std::to_string(c.can_handle_variable_communication_step_size) +
            std::to_string(c.can_interpolate_inputs) +
            std::to_string(c.max_output_derivative_order) +
            std::to_string(c.can_run_asynchronuously) +
            std::to_string(c.can_be_instantiated_only_once_per_process) +
            std::to_string(c.can_not_use_memory_management_functions) +
            std::to_string(c.can_get_and_set_fmu_state) +
            std::to_string(c.can_serialize_fmu_state) +
            std::to_string(c.provides_directional_derivative));
  for (const auto name : kLogCategoryNames) field(out, "log", name);
  const DefaultExperiment& e = info.default_experiment;
  field(out, "experiment",
        format_real(e.start_time) + "," + format_real(e.stop_time) + "," +
            format_real(e.tolerance) + "," + format_real(e.step_size));
  out.append("\n");
  for (const Variable& v : model.variables()) {
    field(out, "vr", std::to_string(v.vr));
    field(out, "name", v.name);
    field(out, "type", to_string(v.type));
    field(out, "causality", to_string(v.causality));
    field(out, "variability", to_string(v.variability));
    field(out, "initial", to_string(v.initial));
    field(out, "unit", v.unit);
    field(out, "description", v.description);
    if (v.has_start) {
      switch (v.type) {
        case Type::real: field(out, "start", format_real(v.start_real)); break;
        case Type::integer: field(out, "start", std::to_string(v.start_integer)); break;
        case Type::boolean: field(out, "start", v.start_boolean ? "true" : "false"); break;
        case Type::string: field(out, "start", v.start_string); break;
      }
    }
    if (v.min) field(out, "min", format_real(*v.min));
    if (v.max) field(out, "max", format_real(*v.max));
    if (v.is_output()) {
      std::string deps;
      for (const ValueReference d : v.dependencies) deps.append(std::to_string(d)).append(",");
      field(out, "dependencies", deps);
    }
    out.append("\n");
  }
  return out;
}

std::string model_guid(const Model& model) {
  const std::string text = canonical_description(model);
  const std::uint64_t a = fnv1a64(text);
  const std::uint64_t b = fnv1a64(text, a ^ 0x9e3779b97f4a7c15ULL);  // second, independent half
  char buf[40];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffffU), static_cast<unsigned>(a & 0xffffU),
                static_cast<unsigned>(b >> 48),
                static_cast<unsigned long long>(b & 0xffffffffffffULL));
  return buf;
}

}  // namespace dualcap::fmu
