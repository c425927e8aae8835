// dualcap info FILE.fmu: what an FMU offers, read from its modelDescription.xml after the FMU
// has been fully loaded (so that "info" also says whether it can run here).
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"

namespace dualcap::cli {
namespace {

using namespace dualcap::master;

constexpr std::array kInfoFlags{
    Flag{"--log-level", "LEVEL", Arity::One, "error, warning (default), info or debug"},
};

constexpr CommandSyntax kInfoSyntax{
    "info", "FILE.fmu|FILE.ssd|FILE.ssp", 1, 1,
    "Loads an FMI 2.0 co-simulation FMU (unpacking it, checking modelDescription.xml and the\n"
    "linux64 binary) and lists its variables, capabilities, default experiment and model structure.\n"
    "For a system (SSP): its components, connections, stepping order and the inputs no connection\n"
    "drives.",
    kInfoFlags};

std::string yes_no(bool value) { return value ? "true" : "false"; }

std::string optional_number(const std::optional<double>& value) {
  return value ? model::to_text(*value) : std::string("-");
}

void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line = "  ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::puts(line.c_str());
  }
}

std::string dependency_list(const model::ModelDescription& md, const model::Unknown& unknown) {
  if (!unknown.dependencies) return "(all knowns)";
  if (unknown.dependencies->empty()) return "(none)";
  std::string text;
  for (std::size_t i = 0; i < unknown.dependencies->size(); ++i) {
    text += (i ? ", " : "") + md.variables[(*unknown.dependencies)[i]].name;
    if (!unknown.dependency_kinds.empty()) text += " [" + std::string(model::to_string(unknown.dependency_kinds[i])) + "]";
  }
  return text;
}

void print_structure(const model::ModelDescription& md, const char* title, const std::vector<model::Unknown>& list) {
  if (list.empty()) return;
  std::printf("\n%s:\n", title);
  std::vector<std::vector<std::string>> rows;
  for (const auto& u : list) rows.push_back({md.variables[u.variable].name, "<-", dependency_list(md, u)});
  print_table(rows);
}

bool is_system_file(const std::string& file) {
  return file.ends_with(".ssd") || file.ends_with(".ssp");
}

// A system: what it is made of and what it leaves undriven.
int system_info(const std::string& file, LoadOptions options) {
  const auto package = ssp::SystemPackage::open(file, options.limits, options.temp_parent);
  // The undriven inputs are listed below, not warned about.
  options.logger = Logger(LogLevel::Error);
  const System system = System::load(package.structure(), options);
  std::printf("file          %s\n", file.c_str());
  std::printf("system        %s\n", system.name().c_str());
  std::printf("\ncomponents (%zu):\n", system.components().size());
  std::vector<std::vector<std::string>> rows{{"name", "model", "FMU"}};
  for (const auto& c : system.components()) rows.push_back({c.name, c.model().model_name, c.fmu->file().string()});
  print_table(rows);
  std::printf("\nconnections: %zu\n", system.couplings().size());
  std::string order;
  for (const std::size_t c : system.order().gauss_seidel) order += (order.empty() ? "" : ", ") + system.components()[c].name;
  std::printf("stepping order (gauss-seidel): %s\n", order.c_str());
  const auto undriven = system.undriven_inputs();
  std::printf("\nundriven inputs (%zu)%s\n", undriven.size(),
              undriven.empty() ? ": none, every component input has a connection" : ", keeping their start value:");
  rows = {};
  for (const Port& port : undriven) {
    const auto& v = system.components()[port.component].model().variables[port.index];
    rows.push_back({system.name_of(port), "start", v.start ? model::to_text(*v.start) : "-", v.unit.empty() ? "-" : v.unit});
  }
  if (!rows.empty()) print_table(rows);
  return 0;
}

}  // namespace

int info_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kInfoSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kInfoSyntax).c_str(), stdout);
    return 0;
  }
  LoadOptions options;
  if (const auto level = args.value("--log-level")) {
    const auto parsed = parse_log_level(*level);
    if (!parsed) throw UsageError("--log-level: \"" + *level + "\" is not error, warning, info or debug");
    options.logger = Logger(*parsed);
  }
  if (is_system_file(args.operands().front())) return system_info(args.operands().front(), std::move(options));
  const auto fmu = Fmu::load(args.operands().front(), std::move(options));
  const auto& md = fmu->model();
  const auto& cs = fmu->co_simulation();

  std::printf("file          %s\n", fmu->file().c_str());
  std::printf("model         %s\n", md.model_name.c_str());
  std::printf("FMI version   %s (co-simulation%s)\n", md.fmi_version.c_str(),
              md.model_exchange_identifier ? ", model exchange" : "");
  std::printf("GUID          %s\n", md.guid.c_str());
  if (!md.description.empty()) std::printf("description   %s\n", md.description.c_str());
  if (!md.author.empty()) std::printf("author        %s\n", md.author.c_str());
  if (!md.version.empty()) std::printf("version       %s\n", md.version.c_str());
  if (!md.generation_tool.empty() || !md.generation_date_and_time.empty()) {
    std::printf("generated by  %s %s\n", md.generation_tool.c_str(), md.generation_date_and_time.c_str());
  }

  std::printf("\nco-simulation capabilities:\n");
  print_table({
      {"modelIdentifier", cs.model_identifier},
      {"canHandleVariableCommunicationStepSize", yes_no(cs.can_handle_variable_communication_step_size)},
      {"canInterpolateInputs", yes_no(cs.can_interpolate_inputs)},
      {"maxOutputDerivativeOrder", std::to_string(cs.max_output_derivative_order)},
      {"canGetAndSetFMUstate", yes_no(cs.can_get_and_set_fmu_state)},
      {"canSerializeFMUstate", yes_no(cs.can_serialize_fmu_state)},
      {"providesDirectionalDerivative", yes_no(cs.provides_directional_derivative)},
      {"canBeInstantiatedOnlyOncePerProcess", yes_no(cs.can_be_instantiated_only_once_per_process)},
      {"canNotUseMemoryManagementFunctions", yes_no(cs.can_not_use_memory_management_functions)},
      {"needsExecutionTool", yes_no(cs.needs_execution_tool)},
      {"canRunAsynchronuously", yes_no(cs.can_run_asynchronuously)},
  });

  const auto& de = md.default_experiment;
  std::printf("\ndefault experiment:\n");
  print_table({{"startTime", optional_number(de.start_time)},
               {"stopTime", optional_number(de.stop_time)},
               {"stepSize", optional_number(de.step_size)},
               {"tolerance", optional_number(de.tolerance)}});

  if (!md.units.empty()) {
    std::printf("\nunits:\n");
    std::vector<std::vector<std::string>> rows;
    for (const auto& unit : md.units) {
      std::string displays;
      for (const auto& d : unit.display_units) displays += (displays.empty() ? "display: " : ", ") + d.name;
      rows.push_back({unit.name, displays});
    }
    print_table(rows);
  }

  std::printf("\nvariables (%zu):\n", md.variables.size());
  std::vector<std::vector<std::string>> rows{
      {"name", "vr", "type", "causality", "variability", "initial", "start", "unit", "description"}};
  for (const auto& v : md.variables) {
    const auto initial = v.effective_initial();
    rows.push_back({v.name, std::to_string(v.value_reference), std::string(model::to_string(v.type)),
                    std::string(model::to_string(v.causality)), std::string(model::to_string(v.variability)),
                    initial ? std::string(model::to_string(*initial)) : "-",
                    !v.start ? "-" : v.type == model::VariableType::String ? model::in_quotes(model::to_text(*v.start))
                                                                           : model::to_text(*v.start), v.unit.empty() ? "-" : v.unit, v.description});
  }
  print_table(rows);
  print_structure(md, "outputs (ModelStructure) and what they depend on", md.model_structure.outputs);
  print_structure(md, "derivatives", md.model_structure.derivatives);
  print_structure(md, "initial unknowns", md.model_structure.initial_unknowns);
  return 0;
}

}  // namespace dualcap::cli
