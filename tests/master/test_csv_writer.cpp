// The results CSV, byte for byte: quoted header, shortest round-trip numbers, 0/1 booleans, quoted strings.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <clocale>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>

#include "dualcap/master/observer/csv_writer.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_edits.hpp"

namespace dualcap::master {
namespace {

using model::VariableType;

TEST(CsvWriter, NumbersReadBackBitForBit) {
  // The shortest text that reads back as the same double: also the values a run never writes
  // (it refuses non-finite rows), so the formatter itself is checked for them.
  const double specials[] = {0.0, -0.0, 0.1, 1.0 / 3.0, -2.5, 1e-300, 6.02214076e23, 1e21, 123456789012345678.0,
                             5e-324, 2.2250738585072009e-308, std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -1e-7};
  for (const double value : specials) {
    const std::string text = format_number(value);
    double back = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(error, std::errc()) << text;
    EXPECT_EQ(end, text.data() + text.size()) << text;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value)) << text;
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;  // what other tools' readers do
  }
  const std::string nan = format_number(std::numeric_limits<double>::quiet_NaN());
  double back = 0.0;
  std::from_chars(nan.data(), nan.data() + nan.size(), back);
  EXPECT_TRUE(std::isnan(back)) << nan;
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(0.1), "0.1");  // fewer digits than %.17g's 0.10000000000000001
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(5e-324), "5e-324");
}

TEST(CsvWriter, WritesTheCrossCheckForm) {
  testing::ScratchDir scratch("csv");
  const auto file = scratch.path() / "out.csv";
  const std::vector<Channel> channels{{"x", VariableType::Real, "m", 0},
                                      {"der(x)", VariableType::Real, "m/s", 1},
                                      {"n", VariableType::Integer, "", 2},
                                      {"on", VariableType::Boolean, "", 3},
                                      {"say \"hi\"", VariableType::String, "", 0}};
  {
    CsvWriter writer(file);
    writer.on_start(channels);
    const std::array<double, 4> first{0.1, -2.0, 7.0, 1.0};
    const std::array<std::string_view, 1> first_text{"plain"};
    writer.on_step(0.0, Sample{channels, first, first_text});
    const std::array<double, 4> second{1.0 / 3.0, 1e-300, -3.0, 0.0};
    const std::array<std::string_view, 1> second_text{"a \"quoted\", comma"};
    writer.on_step(0.30000000000000004, Sample{channels, second, second_text});
    writer.on_end(0.3, RunEnd::Completed);
  }
  EXPECT_EQ(testing::read_text(file),
            "\"time\",\"x\",\"der(x)\",\"n\",\"on\",\"say \"\"hi\"\"\"\n"
            "0,0.1,-2,7,1,\"plain\"\n"
            "0.30000000000000004,0.3333333333333333,1e-300,-3,0,\"a \"\"quoted\"\", comma\"\n");
}

TEST(CsvWriter, IgnoresTheLocale) {
  // A process (or an FMU) that switches to a decimal-comma locale must not change the CSV.
  const char* previous = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = previous ? previous : "C";
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr && std::setlocale(LC_NUMERIC, "fr_FR.UTF-8") == nullptr) {
    GTEST_SKIP() << "no decimal-comma locale installed";
  }
  const std::string text = format_number(0.5);
  std::setlocale(LC_NUMERIC, saved.c_str());
  EXPECT_EQ(text, "0.5");
}

TEST(CsvWriter, ReportsAFileItCannotCreate) {
  testing::ScratchDir scratch("csv");
  EXPECT_THROW(CsvWriter(scratch.path() / "missing-dir" / "out.csv"), std::runtime_error);
}

// An existing results file is replaced only by a run that started; one refused before
// on_start (bad settings, a bad start value) leaves it byte for byte, and a failed run keeps the
// rows it wrote up to the failure.
TEST(CsvWriter, ARunThatNeverStartedLeavesTheOldFile) {
  testing::ScratchDir scratch("csv");
  const auto file = scratch.path() / "keep.csv";
  testing::write_text(file, "precious\n");
  {
    CsvWriter writer(file);
    writer.on_end(0.0, RunEnd::Failed);  // what run() does not even do before on_start: harmless
  }
  EXPECT_EQ(testing::read_text(file), "precious\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path()), {}), 1) << scratch.listing();
}

TEST(CsvWriter, AFailedRunKeepsItsRowsBesideAndLeavesTheFile) {
  testing::ScratchDir scratch("csv");
  const auto file = scratch.path() / "out.csv";
  testing::write_text(file, "precious\n");
  const std::vector<Channel> channels{{"x", VariableType::Real, "", 0}};
  {
    CsvWriter writer(file);
    writer.on_start(channels);
    const std::array<double, 1> value{1.5};
    writer.on_step(0.0, Sample{channels, value, {}});
    EXPECT_EQ(testing::read_text(file), "precious\n");  // not yet
    writer.on_end(0.0, RunEnd::Failed);
    EXPECT_EQ(writer.failed_rows(), scratch.path() / "out.failed.csv");
  }
  EXPECT_EQ(testing::read_text(file), "precious\n");
  EXPECT_EQ(testing::read_text(scratch.path() / "out.failed.csv"), "\"time\",\"x\"\n0,1.5\n");
}

}  // namespace
}  // namespace dualcap::master
