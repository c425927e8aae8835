// documentation/index.html: the unit's equations (hand-written fragment) and tables of its
// variables generated from the declarations, so the page lists exactly what the FMU has.
#include <string>

#include "dualcap/fmu/fingerprint.hpp"
#include "dualcap/fmu/model.hpp"
#include "model_description_writer.hpp"

namespace dualcap::fmu {
namespace {

std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string start_text(const Variable& v) {
  if (!v.has_start) return "";
  switch (v.type) {
    case Type::real: return format_real(v.start_real);
    case Type::integer: return std::to_string(v.start_integer);
    case Type::boolean: return v.start_boolean ? "true" : "false";
    case Type::string: return "\"" + v.start_string + "\"";
  }
  return "";
}

std::string dependency_text(const Model& model, const Variable& v) {
  if (v.dependencies.empty()) return "none (states only)";
  std::string out;
  for (const ValueReference d : v.dependencies) {
    if (!out.empty()) out += ", ";
    out += model.variables()[d].name;
  }
  return out;
}

void table(std::string& out, const Model& model, Causality causality, std::string_view title) {
  bool any = false;
  for (const Variable& v : model.variables()) any = any || v.causality == causality;
  if (!any) return;
  const bool outputs = causality == Causality::output;
  out += "<h2>" + escape(title) + "</h2>\n<table>\n<tr><th>Name</th><th>vr</th><th>Type</th>"
         "<th>Variability</th><th>" + std::string(outputs ? "Depends on inputs" : "Start") +
         "</th><th>Unit</th><th>Description</th></tr>\n";
  for (const Variable& v : model.variables()) {
    if (v.causality != causality) continue;
    out += "<tr><td><code>" + escape(v.name) + "</code></td><td>" + std::to_string(v.vr) +
           "</td><td>" + std::string(to_string(v.type)) + "</td><td>" +
           std::string(to_string(v.variability)) + "</td><td>" +
           escape(outputs ? dependency_text(model, v) : start_text(v)) + "</td><td>" +
           escape(v.unit) + "</td><td>" + escape(v.description) + "</td></tr>\n";
  }
  out += "</table>\n";
}

}  // namespace

std::string documentation_html(const Model& model, std::string_view equations_html) {
  const ModelInfo& info = model.info();
  const DefaultExperiment& e = info.default_experiment;
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escape(info.model_name) + "</title>\n<style>body{font-family:sans-serif;max-width:60em;"
         "margin:auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
         "text-align:left;font-size:90%}</style>\n</head>\n<body>\n";
  out += "<h1>" + escape(info.model_name) + "</h1>\n<p>" + escape(info.description) + "</p>\n";
  out += "<p>FMI 2.0 Co-Simulation, GUID <code>" + escape(model_guid(model)) + "</code>, version " +
         escape(info.version) + ". Default experiment: " + format_real(e.start_time) + " s to " +
         format_real(e.stop_time) + " s, communication step " + format_real(e.step_size) +
         " s, tolerance " + format_real(e.tolerance) + ".</p>\n";
  out += "<p>Capabilities: variable communication step size; get/set and serialize FMU state; "
         "no input interpolation, no output derivatives, no directional derivatives. Inputs are "
         "held constant over each communication step.</p>\n";
  out += "<h2>Equations</h2>\n";
  out += equations_html;
  out += "\n";
  table(out, model, Causality::parameter, "Parameters");
  table(out, model, Causality::input, "Inputs");
  table(out, model, Causality::output, "Outputs");
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace dualcap::fmu
