// Capture sequence (Sec. 4.2): alternation of the arms, impact counting and a copyable state,
// under the earlier capture rule (both hands in contact in one step) and the held grasp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dualcap/controller/capture_sequence.hpp"
#include "dualcap/field_error.hpp"

namespace dualcap::controller {
namespace {

struct Flags {
  bool arm1, arm2;
};

constexpr double kStep = 1e-3;
const GraspParameters kSimultaneous{.rule = CaptureRule::simultaneous_touch};
// Every rising flag an impact that lasts while the overlap does: the alternation on raw flags.
const ImpactParameters kRawFlags{.longest_impact = 0.0, .release_time = 0.0};

// A sequence driven at 1 ms communication points; the tests of the alternation use the earlier
// capture rule, under which a step with both contacts is the capture, on the raw flags.
class Sequence {
 public:
  explicit Sequence(const GraspParameters& grasp = kSimultaneous, const ImpactParameters& impact = kRawFlags)
      : seq_(grasp, impact) {}
  const SequenceState& update(bool a, bool b, RelativeMotion relative = {}, int arm_ahead = 0) {
    const SequenceInputs in{static_cast<double>(n_++) * kStep, {a, b}, relative, arm_ahead};
    return seq_.update(in);
  }
  const SequenceState& state() const { return seq_.state(); }
  void set_state(const SequenceState& s) { seq_.set_state(s); }
  bool operator==(const Sequence&) const = delete;

 private:
  CaptureSequence seq_;
  long n_ = 0;
};

SequenceState run(Sequence& seq, const std::vector<Flags>& steps) {
  for (const Flags& f : steps) seq.update(f.arm1, f.arm2);
  return seq.state();
}

TEST(CaptureSequence, ApproachesUntilTheFirstTouch) {
  Sequence seq;
  EXPECT_EQ(seq.state().phase, Phase::approach);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(seq.update(false, false).phase, Phase::approach);
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(seq.state().tracking_arm, -1);
}

TEST(CaptureSequence, AlternatesTheTrackingArmAndCountsImpacts) {
  Sequence seq;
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
  Sequence seq;
  const SequenceState s = run(seq, {{false, true}, {false, false}, {false, true}, {false, false}});
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 0);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{0, 2}));
}

TEST(CaptureSequence, HandOverInOneStepThenTheFirstArmTracks) {
  Sequence seq;
  // Arm 0 releases in the very step arm 1 touches: never both at once, so no capture.
  SequenceState s = run(seq, {{true, false}, {false, true}});
  EXPECT_EQ(s.phase, Phase::contact);
  s = run(seq, {{false, false}});
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 0);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{1, 1}));
}

TEST(CaptureSequence, CaptureNeedsBothContactsInTheSameStep) {
  Sequence seq;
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
  Sequence seq;
  const SequenceState& s = seq.update(true, true);
  EXPECT_EQ(s.phase, Phase::captured);
  EXPECT_EQ(s.impacts, (std::array<int, 2>{1, 1}));
}

TEST(CaptureSequence, RandomFlagsKeepTheInvariants) {
  std::mt19937 rng(7);
  std::bernoulli_distribution touch(0.3);
  for (int trial = 0; trial < 200; ++trial) {
    Sequence seq;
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
  Sequence original;
  run(original, script);
  const SequenceState saved = original.state();

  Sequence copy = original;  // value semantics
  Sequence restored;
  for (std::size_t i = 0; i < script.size(); ++i) restored.update(false, false);  // the same clock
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

// ---- The held grasp (docs/MODEL.md §5.4)

const GraspParameters kGrasp{};  // the defaults: held grasp, 0.25 s
const RelativeMotion kAtRest{0.001, 0.02};
const RelativeMotion kSliding{0.001, 0.5};  // still spinning on the hands

// n communication points with both hands in contact.
SequenceState hold(Sequence& seq, int n, RelativeMotion relative) {
  for (int i = 0; i < n; ++i) seq.update(true, true, relative);
  return seq.state();
}

TEST(CaptureSequenceGrasp, BothHandsTouchingIsAGraspThatHoldsAfterTheHoldTimeAtRest) {
  Sequence seq(kGrasp);
  seq.update(true, false);  // hand 1 touches (t = 0)
  EXPECT_EQ(seq.update(true, true, kAtRest).phase, Phase::grasp);  // t = 1 ms: both: grasp from here
  const int points = static_cast<int>(std::lround(kGrasp.hold_time / kStep));
  EXPECT_EQ(hold(seq, points - 1, kAtRest).phase, Phase::grasp) << "0.249 s is not yet the hold time";
  EXPECT_EQ(hold(seq, 1, kAtRest).phase, Phase::captured) << "0.25 s of both contacts, the target at rest";
  EXPECT_TRUE(seq.state().grasp.confirmed);
  EXPECT_EQ(seq.state().failed_grasps, 0);
  // Terminal.
  EXPECT_EQ(run(seq, {{false, false}, {true, false}}).phase, Phase::captured);
}

TEST(CaptureSequenceGrasp, AGraspIsNotConfirmedWhileTheTargetMovesOnTheHands) {
  Sequence seq(kGrasp);
  EXPECT_EQ(hold(seq, 600, kSliding).phase, Phase::grasp) << "0.6 s held, but spinning at 0.5 rad/s";
  EXPECT_EQ(hold(seq, 1, RelativeMotion{0.02, 0.0}).phase, Phase::grasp) << "sliding at 20 mm/s";
  EXPECT_EQ(hold(seq, 1, kAtRest).phase, Phase::captured) << "at rest on the robot, long since held";
}

TEST(CaptureSequenceGrasp, AGraspThatOpensReturnsToRepeatedImpacts) {
  Sequence seq(kGrasp);
  hold(seq, 100, kAtRest);  // 0.1 s: a bounce on both hands, shorter than the hold time
  SequenceState s = seq.update(false, true);  // hand 1 leaves first
  EXPECT_EQ(s.phase, Phase::contact) << "hand 2 still touches: both hands hold";
  EXPECT_EQ(s.failed_grasps, 1);
  EXPECT_FALSE(s.grasp.holding);
  s = seq.update(false, false);
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 0) << "the arm that did not release last tracks";
  // A new double touch starts a new grasp with a fresh hold time.
  hold(seq, 200, kAtRest);
  EXPECT_EQ(seq.state().phase, Phase::grasp);
  EXPECT_EQ(hold(seq, 60, kAtRest).phase, Phase::captured);
}

TEST(CaptureSequenceGrasp, WhenBothContactsEndTogetherTheArmTheTargetMovesTowardsTracks) {
  for (const int ahead : {0, 1}) {
    Sequence seq(kGrasp);
    hold(seq, 50, kAtRest);
    const SequenceState& s = seq.update(false, false, {}, ahead);
    EXPECT_EQ(s.phase, Phase::tracking);
    EXPECT_EQ(s.tracking_arm, ahead);
    EXPECT_EQ(s.failed_grasps, 1);
  }
}

TEST(CaptureSequenceGrasp, TheEarlierRuleCapturesAtTheFirstStepWithBothContacts) {
  Sequence held(kGrasp), simultaneous(kSimultaneous);
  EXPECT_EQ(held.update(true, true, kSliding).phase, Phase::grasp);
  EXPECT_EQ(simultaneous.update(true, true, kSliding).phase, Phase::captured);
}

// ---- Impacts under the default ImpactParameters (docs/MODEL.md §4, "Impacts").

TEST(CaptureSequenceImpacts, AChatteringFlagIsOneImpact) {
  Sequence seq(kSimultaneous, ImpactParameters{});
  // A target resting at the touching distance: the flag toggles every communication point.
  for (int i = 0; i < 100; ++i) seq.update(i % 2 == 0, false);
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{1, 0}));
  // The same flags on the raw rule count every rising edge: the debounce is what counts once.
  Sequence raw;
  for (int i = 0; i < 100; ++i) raw.update(i % 2 == 0, false);
  EXPECT_EQ(raw.state().impacts, (std::array<int, 2>{50, 0}));
}

TEST(CaptureSequenceImpacts, AContactThatReopensAfterTheReleaseTimeIsANewImpact) {
  Sequence seq(kSimultaneous, ImpactParameters{});
  for (int i = 0; i < 50; ++i) seq.update(true, false);
  for (int i = 0; i < 20; ++i) seq.update(false, false);  // 20 ms apart > release_time (10 ms)
  EXPECT_EQ(seq.state().phase, Phase::tracking);
  EXPECT_EQ(seq.state().tracking_arm, 1);
  for (int i = 0; i < 50; ++i) seq.update(true, false);
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{2, 0}));
}

TEST(CaptureSequenceImpacts, TheTrackingArmStartsAfterTheReleaseTime) {
  Sequence seq(kSimultaneous, ImpactParameters{});
  for (int i = 0; i < 50; ++i) seq.update(false, true);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(seq.update(false, false).phase, Phase::contact) << i;
  EXPECT_EQ(seq.update(false, false).phase, Phase::tracking);
  EXPECT_EQ(seq.state().tracking_arm, 0);
}

TEST(CaptureSequenceImpacts, AnImpactEndsWhileTheTargetRestsOnTheHand) {
  // The overlap never opens: after the longest single impact the target rests on hand 1, the
  // impact is over and the other arm tracks; the resting touch is not a new impact.
  Sequence seq(kSimultaneous, ImpactParameters{});
  for (int i = 0; i < 250; ++i) EXPECT_EQ(seq.update(true, false).phase, Phase::contact) << i;
  const SequenceState& s = seq.update(true, false);
  EXPECT_EQ(s.phase, Phase::tracking);
  EXPECT_EQ(s.tracking_arm, 1);
  EXPECT_TRUE(s.touch[0].impact_over);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(seq.update(true, false).phase, Phase::tracking);
  EXPECT_EQ(seq.state().impacts, (std::array<int, 2>{1, 0}));
  // The raw rule stays in contact as long as the overlap does: the sequence froze.
  Sequence raw;
  for (int i = 0; i < 751; ++i) raw.update(true, false);
  EXPECT_EQ(raw.state().phase, Phase::contact);
}

TEST(CaptureSequenceImpacts, ParametersAreCheckedNamingTheField) {
  try {
    ImpactParameters{.longest_impact = -1.0}.validate();
    FAIL() << "a negative longest impact was accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "impact.longest_impact");
  }
  EXPECT_THROW(ImpactParameters{.release_time = std::nan("")}.validate(), FieldError);
}

TEST(GraspConfirmation, RelativeMotionIsTheTargetInTheBaseFrame) {
  // A base spinning at 0.4 rad/s carries the point 0.3 m ahead of it at 0.12 m/s sideways: a
  // target moving and spinning exactly so is at rest on the robot.
  const BodyState2 base{{0.0, 0.0}, 0.0, {0.01, 0.0}, 0.4};
  const BodyState2 target{{0.0, 0.3}, 1.0, {0.01 - 0.12, 0.0}, 0.4};
  const RelativeMotion r = relative_motion(base, target);
  EXPECT_NEAR(r.speed, 0.0, 1e-15);
  EXPECT_NEAR(r.spin, 0.0, 1e-15);
  const RelativeMotion spinning = relative_motion(base, {{0.0, 0.3}, 0.0, {0.0, 0.0}, 3.0});
  EXPECT_NEAR(spinning.spin, 2.6, 1e-15);
  EXPECT_NEAR(spinning.speed, std::hypot(0.11, 0.0), 1e-15);
}

TEST(GraspConfirmation, ParametersAreCheckedNamingTheField) {
  GraspParameters p;
  p.hold_time = -1.0;
  EXPECT_THROW(p.validate(), FieldError);
  p = {};
  p.max_relative_spin = 0.0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "grasp.max_relative_spin");
  }
}

}  // namespace
}  // namespace dualcap::controller
