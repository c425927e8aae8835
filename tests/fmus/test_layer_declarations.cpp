// The declaration API, its rules, the GUID and helpers, without a shared object.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dualcap/fmu/fingerprint.hpp"
#include "dualcap/fmu/model.hpp"
#include "dualcap/fmu/resource_uri.hpp"
#include "dualcap/fmu/units.hpp"
#include "importer.hpp"
#include "toy_oscillator.hpp"

namespace dualcap::test {
namespace {

using fmu::Check;
using fmu::Model;

// A model whose declarations a test chooses.
class Declared final : public Model {
 public:
  enum class Variant { good, duplicate, bad_name, bad_unit, dependency_on_parameter, description };
  explicit Declared(Variant variant, std::string unit = "kg", std::string first_description = "Base mass")
      : Model({.model_name = "Declared", .model_identifier = "Declared", .description = "test",
               .default_experiment = {}}) {
    parameter("base.mass", mass_, 7.695, unit, first_description).library_field("base.mass");
    parameter("arm2.link3.mass", link_mass_, 0.2, "kg", "Link mass").library_field("arms[1].links[2].mass");
    parameter("target.mass", target_mass_, 3.55, "kg", "Target mass").library_field("target.mass");
    const auto in = input("arm1.tau[1]", tau_, 0.0, "N.m", "Joint torque");
    switch (variant) {
      case Variant::good:
      case Variant::description: break;
      case Variant::duplicate: input("arm1.tau[1]", other_, 0.0, "N.m", "again"); break;
      case Variant::bad_name: input("arm1..tau", other_, 0.0, "N.m", "bad"); break;
      case Variant::bad_unit: input("arm1.tau[2]", other_, 0.0, "furlong", "bad unit"); break;
      case Variant::dependency_on_parameter:
        output("y", y_, "m", "output").depends_on({fmu::ValueReference{0}});
        break;
    }
    output("x", x_, "m", "An output").depends_on({in});
  }
  void update_initial_outputs() override {}
  void exit_initialization() override {}
  fmu::StepOutcome do_step(double t, double h) override { return fmu::StepOutcome::complete(t + h); }
  void reset() override {}

 private:
  double mass_ = 0, link_mass_ = 0, target_mass_ = 0, tau_ = 0, other_ = 0, x_ = 0, y_ = 0;
};

TEST(LayerDeclarations, ValueReferenceIsTheDeclarationIndex) {
  const Declared m(Declared::Variant::good);
  ASSERT_EQ(m.variables().size(), 5U);
  for (std::size_t i = 0; i < m.variables().size(); ++i) {
    EXPECT_EQ(m.variables()[i].vr, i);
    EXPECT_EQ(m.variable(static_cast<fmu::ValueReference>(i)), &m.variables()[i]);
  }
  EXPECT_EQ(m.variable(5), nullptr);
  EXPECT_EQ(m.find("arm1.tau[1]")->vr, 3U);
  EXPECT_EQ(*m.variables()[0].real, 7.695);  // the declaration wrote the start value
  EXPECT_NO_THROW(m.check_declarations());
}

TEST(LayerDeclarations, BrokenDeclarationsAreRefused) {
  EXPECT_THROW(Declared(Declared::Variant::duplicate).check_declarations(), std::logic_error);
  EXPECT_THROW(Declared(Declared::Variant::bad_name).check_declarations(), std::logic_error);
  EXPECT_THROW(Declared(Declared::Variant::bad_unit).check_declarations(), std::logic_error);
  EXPECT_THROW(Declared(Declared::Variant::dependency_on_parameter).check_declarations(), std::logic_error);
  EXPECT_THROW(Declared(Declared::Variant::description, "kg", "").check_declarations(), std::logic_error);
}

TEST(LayerDeclarations, GuidFollowsTheContent) {
  const std::string a = fmu::model_guid(Declared(Declared::Variant::good));
  EXPECT_EQ(a, fmu::model_guid(Declared(Declared::Variant::good)));  // stable
  EXPECT_EQ(a.size(), 38U);
  EXPECT_EQ(a.front(), '{');
  EXPECT_NE(a, fmu::model_guid(Declared(Declared::Variant::good, "N")));                   // a unit
  EXPECT_NE(a, fmu::model_guid(Declared(Declared::Variant::good, "kg", "Mass of base")));  // a description
}

TEST(LayerDeclarations, ToyGuidIsTheOneInItsDescription) {
  const ToyOscillator toy;
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  EXPECT_EQ(fmu::model_guid(toy), fmu.md().guid);
}

TEST(LayerDeclarations, LibraryErrorsNameTheFmiVariableByTheirField) {
  const Declared m(Declared::Variant::good);
  EXPECT_EQ(fmu::describe_invalid_parameter(m, FieldError("arms[1].links[2].mass", "finite and > 0", -1)),
            "invalid parameter arm2.link3.mass = 0.2: arms[1].links[2].mass must be finite and > 0 (got -1)");
  EXPECT_EQ(fmu::describe_invalid_parameter(m, FieldError("target.mass", "> 0", 0)),
            "invalid parameter target.mass = 3.55: target.mass must be > 0 (got 0)");
  // A field no variable declares: the library's words, unchanged. The field is matched whole
  // ("target.mass_ratio" is another field than "target.mass").
  EXPECT_EQ(fmu::describe_invalid_parameter(m, FieldError("target.mass_ratio", "> 0", 0)),
            "invalid parameter: target.mass_ratio must be > 0 (got 0)");
}

TEST(LayerDeclarations, FileUris) {
  using fmu::file_uri_to_path;
  EXPECT_EQ(file_uri_to_path("file:///tmp/a%20b/resources"), "/tmp/a b/resources");
  EXPECT_EQ(file_uri_to_path("file:/tmp/x"), "/tmp/x");
  EXPECT_EQ(file_uri_to_path("FILE://localhost/tmp/x%2Fy"), "/tmp/x/y");
  EXPECT_EQ(file_uri_to_path("file://remote/tmp/x"), std::nullopt);
  EXPECT_EQ(file_uri_to_path("http://example.org/x"), std::nullopt);
  EXPECT_EQ(file_uri_to_path("file:///bad%zz"), std::nullopt);
  EXPECT_EQ(file_uri_to_path("file:///bad%2"), std::nullopt);
}

TEST(LayerDeclarations, UnitCatalogueIsConsistent) {
  const auto* deg = fmu::find_unit("deg");
  ASSERT_NE(deg, nullptr);
  EXPECT_EQ(deg->rad, 1);
  EXPECT_DOUBLE_EQ(deg->factor * 180.0, std::numbers::pi);
  const auto* nm = fmu::find_unit("N.m");
  const auto* n = fmu::find_unit("N");
  const auto* m = fmu::find_unit("m");
  ASSERT_TRUE(nm && n && m);
  EXPECT_EQ(nm->kg, n->kg + m->kg);  // N.m = N * m
  EXPECT_EQ(nm->m, n->m + m->m);
  EXPECT_EQ(nm->s, n->s + m->s);
  EXPECT_EQ(fmu::find_unit("furlong"), nullptr);
}

TEST(LayerDeclarations, RealFormattingRoundTrips) {
  for (const double x : {0.1, 1e-8, 7.695, 0.0619, 1.0 / 3.0, -2.5e-300}) {
    EXPECT_EQ(std::stod(fmu::format_real(x)), x);
  }
}

}  // namespace
}  // namespace dualcap::test
