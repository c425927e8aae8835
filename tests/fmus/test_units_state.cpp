// FMU state of the three units: get/set and serialize/deserialize continue bit for bit, and a
// state of one unit is refused by another.
#include <gtest/gtest.h>

#include "units.hpp"

namespace dualcap::test {
namespace {


class UnitState : public ::testing::TestWithParam<UnitCase> {};

TEST_P(UnitState, GetSetRoundTripIsBitExact) {
  const LoadedFmu fmu(GetParam().fmu);
  Slave s(fmu, "u");
  s.initialize();
  run_steps(s, GetParam().script, 0, 30, kStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu.lib().GetFMUstate(s.component(), &state), fmi2OK);
  const Trajectory first = run_steps(s, GetParam().script, 30, 70, kStep);
  ASSERT_EQ(fmu.lib().SetFMUstate(s.component(), state), fmi2OK);
  const Trajectory again = run_steps(s, GetParam().script, 30, 70, kStep);
  EXPECT_TRUE(bit_identical(first, again));
  EXPECT_NE(first.front(), first.back());
  std::cout << "[ state    ] " << GetParam().name << ": get/set round trip over 70 steps "
            << (bit_identical(first, again) ? "bit-identical" : "DIFFERS") << ", " << serialize(s, state).size()
            << " bytes serialized\n";
  fmu.lib().FreeFMUstate(s.component(), &state);
}

TEST_P(UnitState, SerializedStateContinuesInAFreshInstance) {
  const LoadedFmu fmu(GetParam().fmu);
  Slave a(fmu, "a");
  a.initialize();
  run_steps(a, GetParam().script, 0, 30, kStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu.lib().GetFMUstate(a.component(), &state), fmi2OK);
  const std::vector<char> bytes = serialize(a, state);
  const Trajectory expected = run_steps(a, GetParam().script, 30, 70, kStep);

  Slave b(fmu, "b");  // never initialized: the state carries the parameters and the mode
  fmi2FMUstate restored = nullptr;
  ASSERT_EQ(fmu.lib().DeSerializeFMUstate(b.component(), bytes.data(), bytes.size(), &restored), fmi2OK);
  EXPECT_EQ(serialize(b, restored), bytes);
  ASSERT_EQ(fmu.lib().SetFMUstate(b.component(), restored), fmi2OK);
  EXPECT_TRUE(bit_identical(run_steps(b, GetParam().script, 30, 70, kStep), expected));
  fmu.lib().FreeFMUstate(a.component(), &state);
  fmu.lib().FreeFMUstate(b.component(), &restored);
}

TEST(UnitStateAcrossUnits, AStateOfAnotherUnitIsRefused) {
  const LoadedFmu plant(DUALCAP_PLANT_FMU), contact(DUALCAP_CONTACT_FMU);
  Slave p(plant, "p");
  p.initialize();
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(plant.lib().GetFMUstate(p.component(), &state), fmi2OK);
  const std::vector<char> bytes = serialize(p, state);
  LogCapture log;
  Slave c(contact, "c", &log);
  fmi2FMUstate out = nullptr;
  EXPECT_EQ(contact.lib().DeSerializeFMUstate(c.component(), bytes.data(), bytes.size(), &out), fmi2Error);
  EXPECT_EQ(out, nullptr);
  EXPECT_TRUE(log.contains("another FMU"));
  plant.lib().FreeFMUstate(p.component(), &state);
}

INSTANTIATE_TEST_SUITE_P(Units, UnitState, ::testing::ValuesIn(unit_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dualcap::test
