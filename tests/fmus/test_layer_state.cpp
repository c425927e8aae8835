// fmi2GetFMUstate/SetFMUstate and serialization through the toy FMU: bit-exact round trips,
// and refusal of buffers that are not this FMU's state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "importer.hpp"
#include "state_checks.hpp"

namespace dualcap::test {
namespace {

const InputScript kForce = [](Slave& s, int k) {
  s.set("force", std::sin(0.37 * k) + 0.1 * (k % 7));
  s.set_int("force_scale", 1 + k % 3);
  s.set_bool("hold", k % 11 == 0);
};
constexpr double kLayerStep = 0.01;

class LayerState : public ::testing::Test {
 protected:
  LoadedFmu fmu{DUALCAP_TOY_FMU};
  LogCapture log;
  const Fmi2Library& f = fmu.lib();
};

TEST_F(LayerState, GetSetRoundTripIsBitExact) {
  Slave s(fmu, "toy", &log);
  s.initialize();
  run_steps(s, kForce, 0, 50, kLayerStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(f.GetFMUstate(s.component(), &state), fmi2OK);
  ASSERT_NE(state, nullptr);
  const Trajectory first = run_steps(s, kForce, 50, 50, kLayerStep);
  ASSERT_EQ(f.SetFMUstate(s.component(), state), fmi2OK);
  const Trajectory again = run_steps(s, kForce, 50, 50, kLayerStep);
  EXPECT_TRUE(bit_identical(first, again));
  // The continuation differs from the start: the state carried something.
  EXPECT_NE(first.front(), first.back());
  // Overwriting a state we handed out keeps the handle.
  fmi2FMUstate same = state;
  ASSERT_EQ(f.GetFMUstate(s.component(), &same), fmi2OK);
  EXPECT_EQ(same, state);
  ASSERT_EQ(f.FreeFMUstate(s.component(), &state), fmi2OK);
  EXPECT_EQ(state, nullptr);
}

TEST_F(LayerState, SerializedStateContinuesInAnotherInstance) {
  Slave a(fmu, "a", &log);
  a.initialize();
  run_steps(a, kForce, 0, 30, kLayerStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(f.GetFMUstate(a.component(), &state), fmi2OK);
  const std::vector<char> bytes = serialize(a, state);
  EXPECT_EQ(serialize(a, state), bytes);  // deterministic
  const Trajectory expected = run_steps(a, kForce, 30, 40, kLayerStep);

  Slave b(fmu, "b", &log);  // only instantiated: the state brings its mode along
  fmi2FMUstate restored = nullptr;
  ASSERT_EQ(f.DeSerializeFMUstate(b.component(), bytes.data(), bytes.size(), &restored), fmi2OK);
  EXPECT_EQ(serialize(b, restored), bytes);  // byte-exact both ways
  ASSERT_EQ(f.SetFMUstate(b.component(), restored), fmi2OK);
  EXPECT_TRUE(bit_identical(run_steps(b, kForce, 30, 40, kLayerStep), expected));
  f.FreeFMUstate(a.component(), &state);
  f.FreeFMUstate(b.component(), &restored);
}

TEST_F(LayerState, TrailingPaddingFromTheImporterIsIgnored) {
  // FMPy's deSerializeFMUstate passes create_string_buffer(bytes): one NUL more than it got.
  Slave a(fmu, "a", &log);
  a.initialize();
  run_steps(a, kForce, 0, 20, kLayerStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(f.GetFMUstate(a.component(), &state), fmi2OK);
  const std::vector<char> bytes = serialize(a, state);
  const Trajectory expected = run_steps(a, kForce, 20, 20, kLayerStep);
  std::vector<char> padded = bytes;
  padded.push_back('\0');
  Slave b(fmu, "b", &log);
  fmi2FMUstate restored = nullptr;
  ASSERT_EQ(f.DeSerializeFMUstate(b.component(), padded.data(), padded.size(), &restored), fmi2OK);
  EXPECT_EQ(serialize(b, restored), bytes);  // the padding is not part of the state
  ASSERT_EQ(f.SetFMUstate(b.component(), restored), fmi2OK);
  EXPECT_TRUE(bit_identical(run_steps(b, kForce, 20, 20, kLayerStep), expected));
  f.FreeFMUstate(a.component(), &state);
  f.FreeFMUstate(b.component(), &restored);
}

TEST_F(LayerState, StateIncludesTheMode) {
  Slave s(fmu, "toy", &log);
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(s.set("init.x", 0.25), fmi2OK);
  fmi2FMUstate in_init = nullptr;
  ASSERT_EQ(f.GetFMUstate(s.component(), &in_init), fmi2OK);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  run_steps(s, kForce, 0, 5, kLayerStep);
  ASSERT_EQ(f.SetFMUstate(s.component(), in_init), fmi2OK);
  EXPECT_EQ(s.step(0.0, kLayerStep), fmi2Error);  // back in initialization mode
  ASSERT_EQ(f.SetFMUstate(s.component(), in_init), fmi2OK);  // allowed in the error state
  EXPECT_EQ(s.real("init.x"), 0.25);
  EXPECT_EQ(s.exit_init(), fmi2OK);
  EXPECT_EQ(s.real("x"), 0.25);
  f.FreeFMUstate(s.component(), &in_init);
}

TEST_F(LayerState, ForeignOrDamagedBuffersAreRefused) {
  Slave s(fmu, "toy", &log);
  s.initialize();
  run_steps(s, kForce, 0, 10, kLayerStep);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(f.GetFMUstate(s.component(), &state), fmi2OK);
  const std::vector<char> good = serialize(s, state);
  auto refused = [&](std::vector<char> bytes, std::size_t size, const char* why) {
    Slave t(fmu, "t", &log);
    fmi2FMUstate out = nullptr;
    log.clear();
    EXPECT_EQ(f.DeSerializeFMUstate(t.component(), bytes.data(), size, &out), fmi2Error) << why;
    EXPECT_EQ(out, nullptr);
    EXPECT_TRUE(log.contains(why)) << why;
  };
  std::vector<char> bad = good;
  bad[0] = 'X';
  refused(bad, bad.size(), "bad magic");
  refused(good, good.size() - 1, "declares");
  bad = good;
  bad[8] = 9;  // format version
  refused(bad, bad.size(), "format version 9");
  bad = good;
  bad[24] ^= 0x40;  // GUID hash
  refused(bad, bad.size(), "another FMU");
  bad = good;
  std::uint64_t declared = 0;  // the size field, after magic and version: one more than the content
  std::memcpy(&declared, bad.data() + 16, sizeof declared);
  ++declared;
  std::memcpy(bad.data() + 16, &declared, sizeof declared);
  bad.push_back(0);
  refused(bad, bad.size(), "does not match");
  char small[8] = {};
  EXPECT_EQ(f.SerializeFMUstate(s.component(), state, small, sizeof small), fmi2Error);
  f.FreeFMUstate(s.component(), &state);
}

}  // namespace
}  // namespace dualcap::test
