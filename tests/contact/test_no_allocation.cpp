// The per-step contact path must not allocate: count global allocations around the calls.
#include <gtest/gtest.h>

#include "allocation_probe.hpp"
#include "counting_operator_new.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"

namespace {
std::atomic<long>& allocation_count = dualcap::testing::operator_new_calls;
}  // namespace

namespace dualcap::contact {
namespace {

TEST(ContactAllocation, EvaluationsAllocateNothing) {
  ContactParameters p;
  p.friction_regularisation = 0.01;
  BodyState2 tip;
  tip.velocity = {0.1, 0.0};
  BodyState2 target;
  target.angular_velocity = 3.0;
  double sink = 0.0;
  const long before = allocation_count.load();
  for (int i = 0; i < 100; ++i) {
    target.position = {0.15 + 0.001 * i, 0.01};  // in and out of contact
    sink += evaluate_tip_contact(p, tip, target).on_target.force.x();
    sink += target_base_distance(BaseGeometry{}, Vec2::Zero(), 0.1, target.position, 0.1);
  }
  EXPECT_EQ(allocation_count.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// The counter itself works: otherwise the test above proves nothing.
TEST(ContactAllocation, CounterSeesAnAllocation) {
  const long before = allocation_count.load();
  dualcap::testing::allocate_once();
  EXPECT_GT(allocation_count.load() - before, 0);
}

}  // namespace
}  // namespace dualcap::contact
