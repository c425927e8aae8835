#include "harnesses.hpp"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/input/input_table.hpp"
#include "dualcap/master/input/start_values.hpp"
#include "dualcap/master/model/parse_model_description.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"

namespace dualcap::fuzz {
namespace {

using master::LoadError;

std::string_view text(Bytes data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// A broken invariant of an accepted input: report and abort, so the fuzzer keeps the input.
[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "dualcap fuzz finding: %s\n", what);
  std::abort();
}

// The model the CSV and --set harnesses read against: every FMI type, inputs and parameters.
const master::model::ModelDescription& feedthrough() {
  static const auto model = master::model::read_model_description(DUALCAP_FUZZ_FEEDTHROUGH_XML);
  return model;
}

}  // namespace

void model_description(Bytes data) {
  try {
    const auto model = master::model::parse_model_description(text(data), "fuzz.xml");
    static_cast<void>(model);
  } catch (const LoadError&) {
  }
}

void input_csv(Bytes data) {
  const auto& model = feedthrough();
  try {
    const auto table = master::InputTable::parse(text(data), model, "fuzz.csv");
    const auto& times = table.times();
    if (times.empty()) finding("an input table without rows was accepted");
    for (std::size_t i = 0; i < times.size(); ++i) {
      if (!std::isfinite(times[i])) finding("a non-finite time was accepted");
      if (i > 0 && times[i] < times[i - 1]) finding("a decreasing time was accepted");
    }
    for (const auto& column : table.columns()) {
      if (column.values.size() != times.size()) finding("a column and the time column differ in length");
      if (column.variable >= model.variables.size()) finding("a column names no variable");
      for (double v : column.values) {
        if (!std::isfinite(v)) finding("a non-finite cell was accepted");
      }
    }
    // Look-ups at, between and outside the rows stay finite.
    const double probes[] = {times.front() - 1.0, times.front(), 0.5 * (times.front() + times.back()),
                             times.back(), times.back() + 1.0};
    for (double t : probes) {
      const auto row = table.row_at(t);
      if (row < -1 || row >= static_cast<std::ptrdiff_t>(times.size())) finding("row_at out of range");
      for (std::size_t c = 0; c < table.columns().size(); ++c) {
        if (!std::isfinite(table.value_at(c, t, true)) || !std::isfinite(table.value_at(c, t, false))) {
          finding("value_at is not finite");
        }
      }
    }
  } catch (const std::invalid_argument&) {
  }
}

void start_value(Bytes data) {
  const auto& model = feedthrough();
  try {
    const auto value = master::parse_start_value(model, text(data));
    if (value.variable >= model.variables.size()) finding("a start value names no variable");
  } catch (const std::invalid_argument&) {
  }
}

void system_structure(Bytes data) {
  const master::ssp::SourceBase base{DUALCAP_FUZZ_SSD_BASE, /*confined=*/true, "fuzz.ssp:"};
  try {
    const auto system = master::ssp::parse_system_structure(text(data), "fuzz.ssd", base);
    static_cast<void>(system);
  } catch (const LoadError&) {
  }
}

void parameter_set(Bytes data) {
  try {
    const auto set = master::ssp::parse_parameter_set(text(data), "fuzz.ssv");
    static_cast<void>(set);
  } catch (const LoadError&) {
  }
}

}  // namespace dualcap::fuzz
