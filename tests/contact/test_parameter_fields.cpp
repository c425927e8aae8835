#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dualcap/contact/parameter_fields.hpp"
#include "parameter_table_checks.hpp"

using namespace dualcap;

TEST(ContactParameterFields, EveryTableReadsWritesAndIsCheckedUnderItsLibraryField) {
  dualcap::testing::expect_table_consistent(contact::contact_parameter_fields(), contact::ContactParameters{});
  dualcap::testing::expect_table_consistent(contact::base_geometry_fields(), contact::BaseGeometry{});
}

TEST(ContactParameterFields, TheSharedGeometryCarriesThePlantsNames) {
  // In a system these are the plant's quantities: one value each (docs/MODEL.md §6).
  std::set<std::string> names;
  for (const auto& f : contact::contact_parameter_fields()) names.insert(f.name);
  for (const auto& f : contact::base_geometry_fields()) names.insert(f.name);
  for (const char* shared : {"tip.radius", "target.radius", "base.width", "base.depth"}) EXPECT_EQ(names.count(shared), 1u) << shared;
}
