#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::scenario {

std::optional<PaperCase> paper_case(int number) {
  for (const PaperCase& c : kPaperCases) {
    if (c.number == number) return c;
  }
  return std::nullopt;
}

}  // namespace dualcap::scenario
