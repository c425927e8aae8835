// The per-step path allocates nothing: operator new is counted around CaptureController::step in
// every phase (this executable's replacement counts; it changes nothing else).
#include <gtest/gtest.h>

#include "allocation_probe.hpp"
#include "counting_operator_new.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "dualcap/controller/capture_controller.hpp"
#include "robot_fixtures.hpp"

namespace {
std::atomic<long>& allocations = dualcap::testing::operator_new_calls;
}  // namespace

namespace dualcap::controller {
namespace {

TEST(CaptureController, StepDoesNotAllocate) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  CaptureController controller(params, ControllerParameters{});
  ControllerInputs in;
  in.q = testing::table2_pose();
  in.qdot << 0.01, -0.02, 0.03, 0.2, -0.1, 0.05, -0.3, 0.15, 0.1;
  in.target.velocity = Vec2(0.03, 0.06);
  in.target.position = Vec2(0.0, 0.3365);
  const long before = allocations.load();
  // approach -> contact -> tracking -> capture, and a damped (stretched) pose.
  for (const std::array<bool, 2> flags :
       {std::array{false, false}, std::array{true, false}, std::array{false, false},
        std::array{false, false}, std::array{true, true}}) {
    in.in_contact = flags;
    controller.step(in);
  }
  in.q[plant::index::arm1 + 1] = 0.0;
  controller.step(in);
  EXPECT_EQ(allocations.load() - before, 0);
  // The counter works: a heap allocation is seen.
  dualcap::testing::allocate_once();
  EXPECT_GT(allocations.load() - before, 0);
}

}  // namespace
}  // namespace dualcap::controller
