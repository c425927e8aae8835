// Capture sequence (Sec. 4.2): alternation of the arms, impact counting, capture only with both
// hands in contact in the same step, and a copyable state.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "dualcap/controller/capture_sequence.hpp"

namespace dualcap::controller {
namespace {

struct Flags {
  bool arm1, arm2;
};

SequenceState run(CaptureSequence& seq, const std::vector<Flags>& steps) {
  for (const Flags& f : steps) seq.update(f.arm1, f.arm2);
  return seq.state();
}

TEST(CaptureSequence, ApproachesUntilTheFirstTouch) {
  CaptureSequence seq;
  EXPECT_EQ(seq.state().phase, Phase::approach);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(seq.update(false, false).phase, Phase::approach);
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(seq.state().tracking_arm, -1);
}

TEST(CaptureSequence, AlternatesTheTrackingArmAndCountsImpacts) {
  CaptureSequence seq;
  int expected_tracker = -1;
  std::array<int, 2> expected_impacts{0, 0};
  // Arm 1 (index 0) hits first, then the arms alternate: 0, 1, 0, 1, ...
  for (int hit = 0; hit < 8; ++hit) {
    const int arm = hit % 2;
    for (int held = 0; held < 5; ++held) {  // a contact lasting several steps is one impact
      const SequenceState& s = seq.update(arm == 0, arm == 1);
      EXPECT_EQ(s.phase, Phase::contact);
      EXPECT_EQ(s.tracking_arm, -1);
    }
    ++expected_impacts[static_cast<std::size_t>(arm)];
    EXPECT_EQ(seq.state().impacts, expected_impacts);
    const SequenceState& s = seq.update(false, false);
    EXPECT_EQ(s.phase, Phase::tracking);
    expected_tracker = 1 - arm;
    EXPECT_EQ(s.tracking_arm, expected_tracker) << "the arm that did not hit last tracks";
    EXPECT_EQ(s.last_contact_arm, arm);
    for (int free = 0; free < 3; ++free)
      EXPECT_EQ(seq.update(false, false).tracking_arm, expected_tracker);
  }
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{4, 4}));
}

TEST(CaptureSequence, SameArmHittingAgainKeepsTheOtherArmTracking) {
  CaptureSequence seq;
  const SequenceState s = run(seq, {{false, true}, {false, false}, {false, true}, {false, false}});
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 0);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{0, 2}));
}

TEST(CaptureSequence, HandOverInOneStepThenTheFirstArmTracks) {
  CaptureSequence seq;
  // Arm 0 releases in the very step arm 1 touches: never both at once, so no capture.
  SequenceState s = run(seq, {{true, false}, {false, true}});
  EXPECT_EQ(s.phase, Phase::contact);
  s = run(seq, {{false, false}});
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 0);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{1, 1}));
}

TEST(CaptureSequence, CaptureNeedsBothContactsInTheSameStep) {
  CaptureSequence seq;
  SequenceState s = run(seq, {{true, false}, {false, false}, {false, true}, {false, false}});
  EXPECT_NE(s.phase, Phase::captured);
  s = run(seq, {{false, true}, {true, true}});
  EXPECT_EQ(s.phase, Phase::captured);
  EXPECT_EQ(s.tracking_arm, -1);
  // Terminal: losing the contacts afterwards does not reopen the sequence.
  s = run(seq, {{false, false}, {true, false}, {false, false}});
  EXPECT_EQ(s.phase, Phase::captured);
}

TEST(CaptureSequence, SimultaneousFirstTouchIsCapture) {
  CaptureSequence seq;
  const SequenceState& s = seq.update(true, true);
  EXPECT_EQ(s.phase, Phase::captured);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{1, 1}));
}

TEST(CaptureSequence, RandomFlagsKeepTheInvariants) {
  std::mt19937 rng(7);
  std::bernoulli_distribution touch(0.3);
  for (int trial = 0; trial < 200; ++trial) {
    CaptureSequence seq;
    std::array<bool, 2> prev{false, false};
    std::array<int, 2> edges{0, 0};
    int last_release = -1;
    bool both_seen = false;
    for (int n = 0; n < 60; ++n) {
      const std::array<bool, 2> f{touch(rng), touch(rng)};
      const SequenceState& s = seq.update(f[0], f[1]);
      for (std::size_t k = 0; k < 2; ++k) {
        if (f[k] && !prev[k]) ++edges[k];
        if (!f[k] && prev[k]) last_release = static_cast<int>(k);
      }
      both_seen = both_seen || (f[0] && f[1]);
      prev = f;
      ASSERT_EQ(s.impacts, edges);
      ASSERT_EQ(s.phase == Phase::captured, both_seen);
      if (both_seen) continue;
      if (f[0] || f[1]) {
        ASSERT_EQ(s.phase, Phase::contact);
      } else if (last_release >= 0) {
        ASSERT_EQ(s.phase, Phase::tracking);
        ASSERT_EQ(s.tracking_arm, 1 - last_release);
      } else {
        ASSERT_EQ(s.phase, Phase::approach);
      }
    }
  }
}

TEST(CaptureSequence, IsCopyableAndItsStateRoundTrips) {
  const std::vector<Flags> script{{false, false}, {true, false}, {true, false},  {false, false},
                                  {false, false}, {false, true}, {false, false}, {true, false}};
  const std::vector<Flags> rest{{false, false}, {false, false}, {false, true}, {false, false},
                                {true, false},  {true, true},   {false, false}};
  CaptureSequence original;
  run(original, script);
  const SequenceState saved = original.state();

  CaptureSequence copy = original;  // value semantics
  CaptureSequence restored;
  restored.set_state(saved);
  EXPECT_EQ(restored.state(), saved);

  for (const Flags& f : rest) {
    const SequenceState a = original.update(f.arm1, f.arm2);
    EXPECT_EQ(copy.update(f.arm1, f.arm2), a);
    EXPECT_EQ(restored.update(f.arm1, f.arm2), a);
  }
  EXPECT_EQ(original.state().phase, Phase::captured);
  // The copy is independent: rewinding it leaves the original alone.
  copy.set_state(saved);
  EXPECT_NE(copy.state(), original.state());
  EXPECT_EQ(copy.state(), saved);
}

}  // namespace
}  // namespace dualcap::controller
