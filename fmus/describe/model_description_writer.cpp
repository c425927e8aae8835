#include "model_description_writer.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "dualcap/fmu/fingerprint.hpp"
#include "dualcap/fmu/model.hpp"
#include "dualcap/fmu/units.hpp"

namespace dualcap::fmu {
namespace {

using tinyxml2::XMLElement;

const char* flag(bool b) { return b ? "true" : "false"; }

std::string index_list(const std::vector<ValueReference>& vrs) {
  std::string out;
  for (const ValueReference vr : vrs) {
    if (!out.empty()) out += ' ';
    out += std::to_string(vr + 1);  // ScalarVariable index is 1-based
  }
  return out;
}

void write_unit_definitions(XMLElement* root, const Model& model) {
  std::set<std::string_view> used;
  for (const Variable& v : model.variables()) {
    if (!v.unit.empty()) used.insert(v.unit);
  }
  if (used.empty()) return;
  XMLElement* defs = root->InsertNewChildElement("UnitDefinitions");
  for (const UnitDefinition& u : unit_catalogue()) {  // catalogue order: stable
    if (used.count(u.name) == 0) continue;
    XMLElement* unit = defs->InsertNewChildElement("Unit");
    unit->SetAttribute("name", std::string(u.name).c_str());
    XMLElement* base = unit->InsertNewChildElement("BaseUnit");
    if (u.kg != 0) base->SetAttribute("kg", u.kg);
    if (u.m != 0) base->SetAttribute("m", u.m);
    if (u.s != 0) base->SetAttribute("s", u.s);
    if (u.rad != 0) base->SetAttribute("rad", u.rad);
    if (u.factor != 1.0) base->SetAttribute("factor", format_real(u.factor).c_str());
  }
}

void write_variable(XMLElement* list, const Variable& v) {
  XMLElement* sv = list->InsertNewChildElement("ScalarVariable");
  sv->SetAttribute("name", v.name.c_str());
  sv->SetAttribute("valueReference", v.vr);
  sv->SetAttribute("description", v.description.c_str());
  sv->SetAttribute("causality", std::string(to_string(v.causality)).c_str());
  sv->SetAttribute("variability", std::string(to_string(v.variability)).c_str());
  if (v.initial != Initial::none) sv->SetAttribute("initial", std::string(to_string(v.initial)).c_str());
  XMLElement* t = sv->InsertNewChildElement(std::string(to_string(v.type)).c_str());
  if (!v.unit.empty()) t->SetAttribute("unit", v.unit.c_str());
  if (v.type == Type::real) {
    if (v.min) t->SetAttribute("min", format_real(*v.min).c_str());
    if (v.max) t->SetAttribute("max", format_real(*v.max).c_str());
  } else if (v.type == Type::integer) {
    if (v.min) t->SetAttribute("min", static_cast<int>(*v.min));
    if (v.max) t->SetAttribute("max", static_cast<int>(*v.max));
  }
  if (v.has_start) {
    switch (v.type) {
      case Type::real: t->SetAttribute("start", format_real(v.start_real).c_str()); break;
      case Type::integer: t->SetAttribute("start", v.start_integer); break;
      case Type::boolean: t->SetAttribute("start", flag(v.start_boolean)); break;
      case Type::string: t->SetAttribute("start", v.start_string.c_str()); break;
    }
  }
}

}  // namespace

std::string model_description_xml(const Model& model) {
  model.check_declarations();
  const ModelInfo& info = model.info();
  const Capabilities& caps = kCapabilities;
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
  XMLElement* root = doc.NewElement("fmiModelDescription");
  doc.InsertEndChild(root);
  root->SetAttribute("fmiVersion", "2.0");
  root->SetAttribute("modelName", info.model_name.c_str());
  root->SetAttribute("guid", model_guid(model).c_str());
  root->SetAttribute("description", info.description.c_str());
  root->SetAttribute("author", info.author.c_str());
  root->SetAttribute("version", info.version.c_str());
  root->SetAttribute("generationTool", "dualcap fmus/describe");
  root->SetAttribute("variableNamingConvention", "structured");
  root->SetAttribute("numberOfEventIndicators", 0);

  XMLElement* cs = root->InsertNewChildElement("CoSimulation");
  cs->SetAttribute("modelIdentifier", info.model_identifier.c_str());
  cs->SetAttribute("needsExecutionTool", "false");
  cs->SetAttribute("canHandleVariableCommunicationStepSize",
                   flag(caps.can_handle_variable_communication_step_size));
  cs->SetAttribute("canInterpolateInputs", flag(caps.can_interpolate_inputs));
  cs->SetAttribute("maxOutputDerivativeOrder", caps.max_output_derivative_order);
  cs->SetAttribute("canRunAsynchronuously", flag(caps.can_run_asynchronuously));
  cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess",
                   flag(caps.can_be_instantiated_only_once_per_process));
  cs->SetAttribute("canNotUseMemoryManagementFunctions",
                   flag(caps.can_not_use_memory_management_functions));
  cs->SetAttribute("canGetAndSetFMUstate", flag(caps.can_get_and_set_fmu_state));
  cs->SetAttribute("canSerializeFMUstate", flag(caps.can_serialize_fmu_state));
  cs->SetAttribute("providesDirectionalDerivative", flag(caps.provides_directional_derivative));

  write_unit_definitions(root, model);

  XMLElement* cats = root->InsertNewChildElement("LogCategories");
  for (std::size_t i = 0; i < kLogCategoryNames.size(); ++i) {
    XMLElement* c = cats->InsertNewChildElement("Category");
    c->SetAttribute("name", std::string(kLogCategoryNames[i]).c_str());
    c->SetAttribute("description", std::string(kLogCategoryDescriptions[i]).c_str());
  }
  XMLElement* all = cats->InsertNewChildElement("Category");
  all->SetAttribute("name", std::string(kLogAll).c_str());
  all->SetAttribute("description", "All of the categories above");

  const DefaultExperiment& e = info.default_experiment;
  XMLElement* de = root->InsertNewChildElement("DefaultExperiment");
  de->SetAttribute("startTime", format_real(e.start_time).c_str());
  de->SetAttribute("stopTime", format_real(e.stop_time).c_str());
  de->SetAttribute("tolerance", format_real(e.tolerance).c_str());
  de->SetAttribute("stepSize", format_real(e.step_size).c_str());

  XMLElement* vars = root->InsertNewChildElement("ModelVariables");
  for (const Variable& v : model.variables()) {
    vars->InsertNewComment((" index " + std::to_string(v.vr + 1) + " ").c_str());
    write_variable(vars, v);
  }

  // Knowns in initialization mode: the inputs and every variable with initial="exact".
  std::vector<ValueReference> exact_knowns;
  for (const Variable& v : model.variables()) {
    if (v.initial == Initial::exact) exact_knowns.push_back(v.vr);
  }
  XMLElement* ms = root->InsertNewChildElement("ModelStructure");
  XMLElement* outputs = nullptr;
  XMLElement* initial = nullptr;
  for (const Variable& v : model.variables()) {
    if (!v.is_output()) continue;
    if (outputs == nullptr) outputs = ms->InsertNewChildElement("Outputs");
    XMLElement* u = outputs->InsertNewChildElement("Unknown");
    u->SetAttribute("index", v.vr + 1);
    u->SetAttribute("dependencies", index_list(v.dependencies).c_str());
  }
  for (const Variable& v : model.variables()) {
    if (!v.is_initial_unknown()) continue;
    if (initial == nullptr) initial = ms->InsertNewChildElement("InitialUnknowns");
    std::vector<ValueReference> deps = v.dependencies;
    deps.insert(deps.end(), exact_knowns.begin(), exact_knowns.end());
    std::sort(deps.begin(), deps.end());
    deps.erase(std::unique(deps.begin(), deps.end()), deps.end());
    XMLElement* u = initial->InsertNewChildElement("Unknown");
    u->SetAttribute("index", v.vr + 1);
    u->SetAttribute("dependencies", index_list(deps).c_str());
  }

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace dualcap::fmu
