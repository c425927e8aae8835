// How a capture run is judged and stopped, whichever engine runs it.
#pragma once

#include "dualcap/direct/contact_coupling.hpp"
#include "dualcap/scenario/outcome.hpp"

namespace dualcap::scenario {

struct RunOptions {
  OutcomeRules rules;
  bool stop_when_decided = true;  // false: keep simulating to rules.end_time (for figures)
  direct::ContactCoupling coupling = direct::ContactCoupling::sampled;  // the in-process engine's
};

}  // namespace dualcap::scenario
