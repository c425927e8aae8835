// Small SSP systems for the tests: SystemStructure.ssd text from a few builders, written into
// a scratch folder next to copies of the test FMUs (resources/<name>.fmu).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "support/paths.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master::testing {

// <ssd:SystemStructureDescription> around `system` (the children of ssd:System) and `tail`
// (ssd:Units, ssd:DefaultExperiment ...), with the ssd/ssc/ssv namespaces declared.
std::string ssd(std::string_view system, std::string_view tail = {});
// <ssd:Component name source="resources/<fmu>.fmu"> with the given children.
std::string component(std::string_view name, std::string_view fmu, std::string_view children);
// <ssd:Connectors> of the given <ssd:Connector>s.
std::string connectors(const std::vector<std::string>& list);
// The ports of the test FMU "ode": input u, output x.
std::string ode_ports();
// <ssd:Connections> around `list` (connection() rows).
std::string connections(const std::vector<std::string>& list);
// <ssd:Connector name kind><ssc:TYPE [unit]/></ssd:Connector>; empty type: no type element.
std::string connector(std::string_view name, std::string_view kind, std::string_view type = "Real",
                      std::string_view unit = {});
std::string connection(std::string_view from_element, std::string_view from, std::string_view to_element,
                       std::string_view to);
// <ssd:ParameterBindings> with one inline parameter set of ssv:Real parameters.
std::string inline_reals(const std::vector<std::pair<std::string, double>>& parameters, std::string_view prefix = {});
// An .ssv file's text of ssv:Real parameters.
std::string parameter_set(const std::vector<std::pair<std::string, double>>& parameters);

// A scratch folder with resources/<fmu>.fmu copied from the test FMUs.
class SystemFolder {
 public:
  explicit SystemFolder(const std::vector<std::string>& fmus, const std::string& tag = "system");
  // Writes `text` to <folder>/<name> and returns the path.
  std::filesystem::path write(const std::string& text, const std::string& name = "SystemStructure.ssd") const;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return dir_.path(); }

 private:
  ScratchDir dir_;
};

}  // namespace dualcap::master::testing
