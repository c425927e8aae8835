// One parameter point of a case or a sweep: a value for every parameter of the three units (by
// name, direct/unit_parameters.hpp), the communication steps, and how the run is judged and
// stopped. Engines turn it into a RunSummary: the FMU engine gives the values to the units as
// start values, the in-process engine sets the libraries' structs through the same tables.
#pragma once

#include <string_view>

#include "dualcap/direct/unit_parameters.hpp"
#include "dualcap/scenario/run_options.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::sweep {

struct RunSpec {
  // The units' defaults, which are the paper's parameter triple of Case 3; cases and sweeps
  // overwrite the triple.
  direct::Settings settings = direct::default_settings();
  double communication_step = 1e-3;  // s (run.step)
  // > 0: sub-steps of at most this length while a hand is in contact (run.contact_step); 0: off.
  double contact_step = 0.0;  // s
  scenario::RunOptions options;

  static RunSpec paper_case(const scenario::PaperCase& c);
  // The value of a unit parameter; std::invalid_argument for a name the system does not have.
  [[nodiscard]] double value(std::string_view name) const;
  // The units' checks (direct::validate) and the outcome rules': std::invalid_argument naming the
  // parameter.
  void validate() const;
};

}  // namespace dualcap::sweep
