// --input tables: parsing with line-numbered refusals, interpolation and hold semantics.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dualcap/master/input/input_table.hpp"
#include "dualcap/master/model/parse_model_description.hpp"
#include "support/expect_error.hpp"
#include "support/paths.hpp"

namespace dualcap::master {
namespace {

using testing::contains_all;
using testing::error_message;

const model::ModelDescription& feedthrough() {
  static const auto md = model::read_model_description(testing::test_fmu_source("feedthrough.xml"));
  return md;
}

std::string csv_refusal(const std::string& csv) {
  return error_message<std::invalid_argument>([&] { (void)InputTable::parse(csv, feedthrough(), "in.csv"); });
}

TEST(InputTable, InterpolatesRealsAndHoldsTheOthers) {
  const auto table = InputTable::parse(
      "\"time\",\"real_in\",\"int_in\",\"bool_in\",\"enum_in\"\r\n"
      "0, 0, 0, 0, 1\r\n"
      "1, 10, 5, true, 3\r\n"
      "1, 20, 6, 0, 2\r\n"  // a jump at t = 1
      "3, 40, 9, 1, 1\r\n"
      "\r\n",
      feedthrough(), "in.csv");
  ASSERT_EQ(table.columns().size(), 4u);
  EXPECT_EQ(table.times().size(), 4u);
  const auto real = [&](double t) { return table.value_at(0, t, true); };
  const auto integer = [&](double t) { return table.value_at(1, t, false); };
  EXPECT_DOUBLE_EQ(real(-1.0), 0.0);   // first value before the table
  EXPECT_DOUBLE_EQ(real(0.25), 2.5);   // linear
  EXPECT_DOUBLE_EQ(real(1.0), 20.0);   // the later row of a jump
  EXPECT_DOUBLE_EQ(real(2.0), 30.0);
  EXPECT_DOUBLE_EQ(real(99.0), 40.0);  // last value after the table
  EXPECT_EQ(integer(0.999), 0.0);      // previous value
  EXPECT_EQ(integer(1.0), 6.0);
  EXPECT_EQ(integer(2.9), 6.0);
  EXPECT_EQ(integer(3.0), 9.0);
  EXPECT_EQ(table.value_at(2, 1.5, false), 0.0);
  EXPECT_EQ(table.value_at(2, 0.5, false), 0.0);
  EXPECT_EQ(table.value_at(3, 3.5, false), 1.0);
}

TEST(InputTable, ACommunicationPointAHairBelowARowTimeCountsAsThatTime) {
  const auto table = InputTable::parse("time,int_in\n0,0\n0.7,1\n", feedthrough(), "in.csv");
  const double just_below = std::nextafter(0.7, 0.0);
  EXPECT_EQ(table.value_at(0, just_below, false), 1.0);
  EXPECT_EQ(table.value_at(0, 0.69, false), 0.0);
}

TEST(InputTable, RefusesBadTablesWithTheLine) {
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in\n0,1\n0.5,abc\n"), {"in.csv:3: column \"real_in\": \"abc\" is not a finite number"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in\n0,1\n0.5,nan\n"), {"in.csv:3:", "is not a finite number"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in\n0,1\n0.5,2\n0.4,3\n"),
                           {"in.csv:4: time 0.4 is before the previous row's 0.5 (time must not decrease)"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in,speed\n0,1,2\n"), {"in.csv:1: column \"speed\": no such variable"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_out\n0,1\n"), {"in.csv:1: column \"real_out\" is not an input (causality=\"output\")"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,string_in\n0,1\n"), {"in.csv:1: column \"string_in\" is a String input"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in,real_in\n0,1,1\n"), {"in.csv:1: column \"real_in\" appears twice"}));
  EXPECT_TRUE(contains_all(csv_refusal("t,real_in\n0,1\n"), {"in.csv:1: the first column must be \"time\""}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in\n\n0,1,2\n"), {"in.csv:3: 3 cells, expected 2"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,int_in\n0,1.5\n"), {"in.csv:2: column \"int_in\": \"1.5\" is not a 32-bit integer"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,bool_in\n0,2\n"), {"in.csv:2: column \"bool_in\": \"2\" is not a Boolean"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,real_in\n"), {"no data rows after the header"}));
  EXPECT_TRUE(contains_all(csv_refusal(""), {"empty file"}));
  EXPECT_TRUE(contains_all(csv_refusal("time,\"real_in\n0,1\n"), {"in.csv:1: unterminated quote"}));
}

TEST(InputTable, SplitsQuotedCells) {
  std::vector<std::string> cells;
  ASSERT_TRUE(split_csv_line(R"("a,b",c,"say ""x""",)", cells));
  EXPECT_EQ(cells, (std::vector<std::string>{"a,b", "c", "say \"x\"", ""}));
}

}  // namespace
}  // namespace dualcap::master
