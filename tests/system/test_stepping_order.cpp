// The stepping order derived from the couplings and the FMUs' ModelStructure: units whose
// outputs depend on their inputs step first, in dependency order, state units last; the
// propagation order of initialization; units that read each other's direct outputs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "support/expect_error.hpp"
#include "support/system_files.hpp"

namespace dualcap::master::testing {
namespace {

const std::string kRealIntFeedthroughPorts = connectors({connector("real_in", "input"), connector("real_out", "output"),
                                                  connector("int_in", "input", "Integer"),
                                                  connector("int_out", "output", "Integer")});

std::string elements(const std::vector<std::pair<std::string, std::string>>& units) {
  std::string text = "<ssd:Elements>\n";
  for (const auto& [name, fmu] : units) {
    text += component(name, fmu, fmu == "feedthrough" ? kRealIntFeedthroughPorts : ode_ports());
  }
  return text + "</ssd:Elements>\n";
}

class SteppingOrderTest : public ::testing::Test {
 protected:
  SteppingOrderTest() : folder_({"feedthrough", "coupled_dahlquist"}, "order") {}
  System load(const std::string& system) const {
    return System::load(ssp::SystemPackage::open(folder_.write(ssd(system))).structure());
  }
  static std::vector<std::string> names(const System& system) {
    std::vector<std::string> out;
    for (const std::size_t u : system.order().gauss_seidel) out.push_back(system.components()[u].name);
    return out;
  }
  SystemFolder folder_;
};

TEST_F(SteppingOrderTest, FeedthroughUnitStepsBeforeTheStateUnitItFeeds) {
  // The capture pattern in miniature: the state unit (ode, declared first) drives the
  // feedthrough unit (ft), whose output drives the state unit back.
  const auto system = load(elements({{"ode", "coupled_dahlquist"}, {"ft", "feedthrough"}}) +
                           connections({connection("ode", "x", "ft", "real_in"), connection("ft", "real_out", "ode", "u")}));
  EXPECT_FALSE(system.components()[0].direct_feedthrough);
  EXPECT_TRUE(system.components()[1].direct_feedthrough);
  EXPECT_EQ(names(system), (std::vector<std::string>{"ft", "ode"}));
  EXPECT_TRUE(system.order().lagging.empty());
  // Initialization: read x, set ft's input, read ft's output (get-after-set), set ode's input.
  const auto& init = system.order().initialization;
  ASSERT_EQ(init.size(), 4u);
  std::vector<std::string> steps;
  for (const auto& s : init) {
    steps.push_back((s.action == InitializationStep::Action::SetInput ? "set " : "get ") +
                    system.name_of(Port{s.component, s.variable}));
  }
  EXPECT_EQ(steps, (std::vector<std::string>{"get ode.x", "set ft.real_in", "get ft.real_out", "set ode.u"}));
}

TEST_F(SteppingOrderTest, ChainOfFeedthroughsStepsInDependencyOrderWhateverTheDeclarationOrder) {
  const auto system = load(elements({{"c1", "feedthrough"}, {"c2", "feedthrough"}, {"ode", "coupled_dahlquist"},
                                     {"c3", "feedthrough"}}) +
                           connections({connection("c2", "real_out", "c1", "real_in"), connection("c3", "real_out", "c2", "real_in"),
                                  connection("ode", "x", "c3", "real_in"), connection("c1", "real_out", "ode", "u")}));
  EXPECT_EQ(names(system), (std::vector<std::string>{"c3", "c2", "c1", "ode"}));
}

TEST_F(SteppingOrderTest, StateUnitsCoupledToEachOtherStepInDeclarationOrder) {
  const auto system = load(elements({{"b", "coupled_dahlquist"}, {"a", "coupled_dahlquist"}}) +
                           connections({connection("a", "x", "b", "u"), connection("b", "x", "a", "u")}));
  EXPECT_EQ(names(system), (std::vector<std::string>{"b", "a"}));
  EXPECT_TRUE(system.order().lagging.empty()) << "a state output is valid at t_n in either order";
}

TEST_F(SteppingOrderTest, UnitsReadingEachOthersDirectOutputsWithoutALoopReportTheLaggingCoupling) {
  // a.real_out -> b.real_in and b.int_out -> a.int_in: no cycle of direct dependencies (real and
  // int paths are separate), but each unit needs the other's new output: one must lag.
  const auto system = load(elements({{"a", "feedthrough"}, {"b", "feedthrough"}}) +
                           connections({connection("a", "real_out", "b", "real_in"), connection("b", "int_out", "a", "int_in")}));
  EXPECT_EQ(names(system), (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(system.order().lagging.size(), 1u);
  const auto& lagging = system.couplings()[system.order().lagging.front()];
  EXPECT_EQ(system.name_of(lagging.from), "b.int_out");
}

TEST_F(SteppingOrderTest, LoopThroughThreeUnitsIsNamedInFull) {
  const auto message = error_message<LoadError>([&] {
    (void)load(elements({{"a", "feedthrough"}, {"b", "feedthrough"}, {"c", "feedthrough"}}) +
               connections({connection("b", "real_out", "c", "real_in"), connection("a", "real_out", "b", "real_in"),
                      connection("c", "real_out", "a", "real_in")}));
  });
  EXPECT_TRUE(contains_all(message, {"algebraic loop",
                                     "b.real_out -> c.real_in -> c.real_out -> a.real_in -> a.real_out -> b.real_in -> "
                                     "b.real_out"}))
      << message;
}

TEST_F(SteppingOrderTest, ConnectingAUnitToItselfThroughADirectDependencyIsALoop) {
  const auto message = error_message<LoadError>([&] {
    (void)load(elements({{"a", "feedthrough"}}) + connections({connection("a", "real_out", "a", "real_in")}));
  });
  EXPECT_TRUE(contains_all(message, {"algebraic loop", "a.real_out -> a.real_in -> a.real_out"})) << message;
}

}  // namespace
}  // namespace dualcap::master::testing
