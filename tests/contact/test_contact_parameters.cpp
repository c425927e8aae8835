// validate(): every bad field is rejected with its name and value; good values pass.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"

namespace dualcap::contact {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// The message of the std::invalid_argument thrown by f, or "" when nothing is thrown.
template <class F>
std::string rejection_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

using Field = double ContactParameters::*;

struct BadValue {
  Field field;
  const char* name;
  double value;
  const char* printed;
};

TEST(ContactParameters, DefaultsAreValid) {
  EXPECT_NO_THROW(ContactParameters{}.validate());
  EXPECT_NO_THROW(BaseGeometry{}.validate());
}

TEST(ContactParameters, ZeroCoefficientsAreAllowed) {
  ContactParameters p;
  p.stiffness = 0.0;
  p.damping = 0.0;
  p.friction = 0.0;
  p.friction_regularisation = 0.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(ContactParameters, RejectsEachBadFieldNamingFieldAndValue) {
  const BadValue cases[] = {
      {&ContactParameters::stiffness, "stiffness", -1.0, "-1"},
      {&ContactParameters::stiffness, "stiffness", nan, "nan"},
      {&ContactParameters::damping, "damping", -0.5, "-0.5"},
      {&ContactParameters::damping, "damping", inf, "inf"},
      {&ContactParameters::friction, "friction", -0.1, "-0.1"},
      {&ContactParameters::friction, "friction", nan, "nan"},
      {&ContactParameters::tip_radius, "tip_radius", 0.0, "0"},
      {&ContactParameters::tip_radius, "tip_radius", -0.1, "-0.1"},
      {&ContactParameters::tip_radius, "tip_radius", nan, "nan"},
      {&ContactParameters::target_radius, "target_radius", 0.0, "0"},
      {&ContactParameters::target_radius, "target_radius", -2.5, "-2.5"},
      {&ContactParameters::target_radius, "target_radius", nan, "nan"},
      {&ContactParameters::friction_regularisation, "friction_regularisation", -1e-3, "-0.001"},
      {&ContactParameters::friction_regularisation, "friction_regularisation", nan, "nan"},
  };
  for (const BadValue& c : cases) {
    ContactParameters p;
    p.*c.field = c.value;
    const std::string message = rejection_message([&] { p.validate(); });
    SCOPED_TRACE(std::string(c.name) + " = " + c.printed);
    ASSERT_FALSE(message.empty()) << "accepted";
    EXPECT_NE(message.find(std::string("ContactParameters.") + c.name), std::string::npos) << message;
    EXPECT_NE(message.find(c.printed), std::string::npos) << message;
  }
}

TEST(ContactParameters, RejectsUnknownNormalLaw) {
  ContactParameters p;
  p.normal_law = static_cast<NormalLaw>(7);
  const std::string message = rejection_message([&] { p.validate(); });
  EXPECT_NE(message.find("ContactParameters.normal_law"), std::string::npos) << message;
  EXPECT_NE(message.find('7'), std::string::npos) << message;
}

TEST(BaseGeometry, RejectsNonPositiveOrNanSides) {
  BaseGeometry g;
  g.width = 0.0;
  std::string message = rejection_message([&] { g.validate(); });
  EXPECT_NE(message.find("BaseGeometry.width"), std::string::npos) << message;
  g = BaseGeometry{};
  g.depth = nan;
  message = rejection_message([&] { g.validate(); });
  EXPECT_NE(message.find("BaseGeometry.depth"), std::string::npos) << message;
  EXPECT_NE(message.find("nan"), std::string::npos) << message;
}

}  // namespace
}  // namespace dualcap::contact
