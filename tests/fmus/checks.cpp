#include "checks.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace dualcap::test {

std::vector<std::string> model_structure_problems(const ModelDescription& md) {
  std::vector<std::string> problems;
  auto at = [&](std::size_t index) -> const ScalarVariable* {
    return index >= 1 && index <= md.variables.size() ? &md.variables[index - 1] : nullptr;
  };
  auto check_list = [&](const std::string& where, const std::vector<Unknown>& listed,
                        const std::vector<std::size_t>& expected, bool initial) {
    std::vector<std::size_t> got;
    for (const auto& u : listed) got.push_back(u.index);
    if (got != expected) {
      problems.push_back(where + ": lists " + std::to_string(got.size()) + " unknowns, expected " +
                         std::to_string(expected.size()) + " in index order");
    }
    for (const auto& u : listed) {
      if (!u.dependencies) continue;  // absent: depends on all knowns, legal
      const auto& d = *u.dependencies;
      if (!std::is_sorted(d.begin(), d.end()) || std::adjacent_find(d.begin(), d.end()) != d.end()) {
        problems.push_back(where + " index " + std::to_string(u.index) + ": dependencies not ascending/unique");
      }
      for (const std::size_t k : d) {
        const ScalarVariable* v = at(k);
        const bool known = v != nullptr && (v->causality == "input" ||
                                            (initial && v->initial == "exact"));
        if (!known) {
          problems.push_back(where + " index " + std::to_string(u.index) + " depends on " +
                             std::to_string(k) + ", which is not a known");
        }
      }
    }
  };
  std::vector<std::size_t> outputs, initial_unknowns;
  for (const auto& v : md.variables) {
    if (v.causality == "output") {
      outputs.push_back(v.index);
      const std::string initial = v.initial.empty() ? "calculated" : v.initial;
      if (initial == "approx" || initial == "calculated") initial_unknowns.push_back(v.index);
    }
    if (v.causality == "calculatedParameter") initial_unknowns.push_back(v.index);
  }
  std::sort(initial_unknowns.begin(), initial_unknowns.end());
  if (!outputs.empty() && !md.has_outputs_element) problems.push_back("Outputs element missing");
  if (!initial_unknowns.empty() && !md.has_initial_unknowns_element) {
    problems.push_back("InitialUnknowns element missing");
  }
  check_list("Outputs", md.outputs, outputs, false);
  check_list("InitialUnknowns", md.initial_unknowns, initial_unknowns, true);
  return problems;
}

std::vector<std::string> variable_problems(const ModelDescription& md) {
  std::vector<std::string> problems;
  std::set<std::string> names;
  std::set<std::pair<std::string, fmi2ValueReference>> vrs;
  const std::set<std::string> units(md.units.begin(), md.units.end());
  const std::regex structured(R"(^[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+(,[0-9]+)*\])?(\.[A-Za-z_][A-Za-z0-9_]*(\[[0-9]+(,[0-9]+)*\])?)*$)");
  for (const auto& v : md.variables) {
    auto bad = [&](const std::string& why) { problems.push_back(v.name + ": " + why); };
    if (!names.insert(v.name).second) bad("duplicate name");
    if (!vrs.insert({v.type, v.vr}).second) bad("duplicate value reference");
    if (md.naming_convention == "structured" && !std::regex_match(v.name, structured)) bad("not a structured name");
    if (v.description.empty()) bad("no description");
    if (!v.unit.empty() && units.count(v.unit) == 0) bad("unit " + v.unit + " not in UnitDefinitions");
    if (v.type != "Real" && v.variability == "continuous") bad("only Reals may be continuous");
    const std::string initial = v.initial;
    if (v.causality == "parameter") {
      if (v.variability != "fixed" && v.variability != "tunable") bad("parameter not fixed/tunable");
      if (!(initial.empty() || initial == "exact")) bad("parameter with initial " + initial);
      if (!v.start) bad("parameter without start");
    } else if (v.causality == "input") {
      if (!initial.empty()) bad("input must not have initial");
      if (!v.start) bad("input without start");
    } else if (v.causality == "output") {
      if (v.variability == "fixed" || v.variability == "tunable") bad("output fixed/tunable");
      if ((initial.empty() || initial == "calculated") && v.start) bad("calculated output with start");
      if ((initial == "exact" || initial == "approx") && !v.start) bad("output without start");
    }
  }
  return problems;
}

CommandResult run_command(const std::string& command) {
  CommandResult r;
  const std::string full = command + " 2>&1";
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<std::string> exported_symbols(const std::filesystem::path& so) {
  const auto r = run_command("nm -D --defined-only '" + so.string() + "'");
  std::vector<std::string> out;
  std::istringstream in(r.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string addr, kind, name;
    if (fields >> addr >> kind >> name) out.push_back(name);
  }
  return out;
}

std::vector<std::string> needed_libraries(const std::filesystem::path& so) {
  const auto r = run_command("ldd '" + so.string() + "'");
  std::vector<std::string> out;
  std::istringstream in(r.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    if (fields >> name) out.push_back(std::filesystem::path(name).filename().string());
  }
  return out;
}

std::vector<std::string> ldd_paths(const std::filesystem::path& so) {
  const auto r = run_command("ldd '" + so.string() + "'");
  std::vector<std::string> out;
  std::istringstream in(r.output);
  std::string token;
  while (in >> token) {
    if (!token.empty() && token[0] == '/') out.push_back(token);
  }
  return out;
}

std::string dynamic_section(const std::filesystem::path& so) {
  return run_command("readelf -d '" + so.string() + "'").output;
}

}  // namespace dualcap::test
