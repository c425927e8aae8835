// Block calls whose value references ascend one by one: the layer checks the first of a run of
// like slots (same type, settable in the same states) for all of them. These tests walk every
// pair of neighbouring value references of each unit, so a run that reached past a change of
// type or of settability would let a wrong value through and fail here.
#include <gtest/gtest.h>

#include <vector>

#include "units.hpp"

namespace dualcap::test {
namespace {

// FMI 2.0 §4.2.4: in stepComplete, fmi2Set may write inputs and tunable parameters only.
bool settable_when_stepping(const ScalarVariable& v) {
  return v.causality == "input" || (v.causality == "parameter" && v.variability == "tunable");
}

// The variables by value reference; the units number them 0, 1, 2, ... without gaps.
std::vector<const ScalarVariable*> by_value_reference(const ModelDescription& md) {
  std::vector<const ScalarVariable*> out(md.variables.size(), nullptr);
  for (const auto& v : md.variables) {
    if (v.vr >= out.size() || out[v.vr] != nullptr) ADD_FAILURE() << v.name << ": value references not 0..n-1";
    else out[v.vr] = &v;
  }
  return out;
}

// Calls check(slave, first, next) for each pair of neighbouring value references that
// `wanted` selects, on a fresh instance after `steps` steps of the unit's script. check returns
// true where the pair is a boundary; the count of those is returned.
template <class Wanted, class Check>
int walk_pairs(const UnitCase& unit, int steps, Wanted wanted, Check check) {
  const LoadedFmu fmu(unit.fmu);
  const auto vars = by_value_reference(fmu.md());
  int boundaries = 0;
  for (std::size_t r = 0; r + 1 < vars.size(); ++r) {
    if (!wanted(*vars[r], *vars[r + 1])) continue;
    LogCapture log;
    Slave s(fmu, "u", &log);
    s.initialize();
    run_steps(s, unit.script, 0, steps, kStep);
    if (check(s, log, *vars[r], *vars[r + 1])) ++boundaries;
  }
  return boundaries;
}

// Each neighbour pair (r, r+1) with r a Real: fmi2GetReal of both. Counts the pairs that end in
// another type, where the call must fail on r+1.
int check_get_pairs(const UnitCase& unit) {
  const int boundaries = walk_pairs(
      unit, 5, [](const ScalarVariable& first, const ScalarVariable&) { return first.type == "Real"; },
      [](Slave& s, const LogCapture& log, const ScalarVariable& first, const ScalarVariable& next) {
        const fmi2ValueReference block[] = {first.vr, next.vr};
        fmi2Real values[2] = {};
        const fmi2Status status = s.lib().GetReal(s.component(), block, 2, values);
        if (next.type == "Real") {
          EXPECT_EQ(status, fmi2OK) << first.name << ", " << next.name;
          EXPECT_EQ(values[0], s.real(first.name)) << first.name;
          EXPECT_EQ(values[1], s.real(next.name)) << next.name;
          return false;
        }
        EXPECT_EQ(status, fmi2Error) << first.name << ", then the " << next.type << " " << next.name;
        EXPECT_TRUE(log.contains(next.name + " (vr " + std::to_string(next.vr) + ") is a " + next.type +
                                 ", not a Real"))
            << next.name;
        return true;
      });
  std::cout << "[ blocks   ] " << unit.name << ": " << boundaries << " Real -> other-type neighbours\n";
  return boundaries;
}

// Each neighbour pair of Reals whose first is settable in stepComplete: fmi2SetReal of both.
// Counts the pairs that end in one that is not settable, where nothing may be written.
int check_set_pairs(const UnitCase& unit) {
  const int boundaries = walk_pairs(
      unit, 0,
      [](const ScalarVariable& first, const ScalarVariable& next) {
        return first.type == "Real" && next.type == "Real" && settable_when_stepping(first);
      },
      [](Slave& s, const LogCapture& log, const ScalarVariable& first, const ScalarVariable& next) {
        const double before = s.real(first.name);
        const fmi2ValueReference block[] = {first.vr, next.vr};
        const fmi2Real values[] = {before + 0.25, 0.5};
        const fmi2Status status = s.lib().SetReal(s.component(), block, 2, values);
        if (settable_when_stepping(next)) {
          EXPECT_EQ(status, fmi2OK) << first.name << ", " << next.name;
          EXPECT_EQ(s.real(first.name), before + 0.25) << first.name;
          EXPECT_EQ(s.real(next.name), 0.5) << next.name;
          return false;
        }
        EXPECT_EQ(status, fmi2Error) << first.name << ", then the " << next.causality << " " << next.name;
        EXPECT_TRUE(log.contains(next.name + " (vr " + std::to_string(next.vr) + ", causality " + next.causality +
                                 ", variability " + next.variability + ") cannot be set in state stepComplete"))
            << next.name;
        EXPECT_EQ(s.real(first.name), before) << "all or nothing: " << first.name << " not written";
        return true;
      });
  std::cout << "[ blocks   ] " << unit.name << ": " << boundaries << " settable -> fixed Real neighbours\n";
  return boundaries;
}

// Over the three units, with their declarations' boundaries counted, so that the walk cannot
// pass without meeting one.
int boundaries_in_units(int (*check)(const UnitCase&)) {
  int boundaries = 0;
  for (const UnitCase& unit : unit_cases()) {
    SCOPED_TRACE(unit.name);
    boundaries += check(unit);
  }
  return boundaries;
}

TEST(UnitBlocks, AscendingGetStopsAtAChangeOfType) { EXPECT_GT(boundaries_in_units(check_get_pairs), 0); }

TEST(UnitBlocks, AscendingSetStopsAtAChangeOfSettability) { EXPECT_GT(boundaries_in_units(check_set_pairs), 0); }

}  // namespace
}  // namespace dualcap::test
