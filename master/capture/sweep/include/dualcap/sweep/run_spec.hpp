// One parameter point of a case or a sweep: the scenario (every parameter of the three units)
// and how the run is judged and stopped. Engines turn it into a RunSummary.
#pragma once

#include "dualcap/direct/scenario.hpp"
#include "dualcap/scenario/direct_run.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::sweep {

struct RunSpec {
  // The defaults of the units with the paper's parameter triple of Case 3 (the units' own
  // defaults); cases and sweeps overwrite the triple.
  direct::Scenario scenario = direct::Scenario::paper(65.0, 7.0, 0.25);
  scenario::RunOptions options;

  static RunSpec paper_case(const scenario::PaperCase& c);
  // The scenario's and the outcome rules' validate(): std::invalid_argument naming the field.
  void validate() const;
};

}  // namespace dualcap::sweep
