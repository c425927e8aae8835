// MATLAB results: names MATLAB accepts, and special values that come back bit for bit through
// scipy.io.loadmat (the reader the users' Python tools have; MATLAB and Octave read MAT 5 too).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../support/mat_check.hpp"
#include "dualcap/master/io/mat_file.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master {
namespace {

TEST(MatFile, NamesAreOnesMatlabAccepts) {
  const std::vector<std::string> names{"plant.base.x", "time", "der(x)", "3d", "_a", std::string(80, 'a'),
                                       std::string(80, 'a'), "plant_base_x"};
  const auto fields = matlab_names(names);
  EXPECT_EQ(fields[0], "plant_base_x");
  EXPECT_EQ(fields[1], "time");
  EXPECT_EQ(fields[2], "der_x_");
  EXPECT_EQ(fields[3], "x3d");
  EXPECT_EQ(fields[4], "x_a");
  EXPECT_EQ(fields[5], std::string(63, 'a'));
  EXPECT_EQ(fields[6], std::string(61, 'a') + "_2");
  EXPECT_EQ(fields[7], "plant_base_x_2");
}

TEST(MatFile, SpecialValuesComeBackBitForBit) {
  if (!dualcap::testing::python_has_scipy()) GTEST_SKIP() << "/usr/bin/python3 has no scipy (python3-scipy)";
  testing::ScratchDir scratch("mat");
  const auto file = scratch.path() / "special.mat";
  const std::vector<double> values{std::numeric_limits<double>::quiet_NaN(),
                                   -0.0,
                                   0.0,
                                   std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   0.1};
  {
    MatFile mat(file);
    const std::vector<std::string> words{"a \"b\"", "", "ü", "x", "y", "z", "1", "2", "3"};
    const std::vector<MatColumn> columns{{"v.a", "m", "special values", false, values, {}},
                                         {"words", "", "", true, {}, words}};
    mat.write_columns(columns);
    mat.commit();
  }
  const auto out = dualcap::testing::run_python(R"(
import struct, sys, scipy.io
m = scipy.io.loadmat(sys.argv[1])
s = m['signals'][0, 0]
print(' '.join(struct.pack('<d', float(v)).hex() for v in s['v_a'][:, 0]))
print('|'.join(str(w[0]) if w.size else '' for w in s['words'][:, 0]))
print(str(m['names'][0, 0][0]), str(m['fields'][0, 0][0]), str(m['units'][0, 0][0]))
)", {file});
  std::string expected;
  for (const double v : values) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    std::string hex;
    for (int byte = 0; byte < 8; ++byte) {  // little-endian bytes, as struct.pack('<d')
      char two[3];
      std::snprintf(two, sizeof two, "%02x", static_cast<unsigned>((bits >> (8 * byte)) & 0xffU));
      hex += two;
    }
    expected += (expected.empty() ? "" : " ") + hex;
  }
  EXPECT_EQ(out, expected + "\na \"b\"||ü|x|y|z|1|2|3\nv.a v_a m\n");
}

TEST(MatFile, NotCommittedLeavesTheEarlierFile) {
  testing::ScratchDir scratch("mat");
  const auto file = scratch.path() / "keep.mat";
  {
    MatFile mat(file);
    mat.write_columns(std::vector<MatColumn>{{"x", "", "", false, {1.0}, {}}});
    mat.commit();
  }
  const auto size = std::filesystem::file_size(file);
  {
    MatFile mat(file);
    mat.write_columns(std::vector<MatColumn>{{"x", "", "", false, {1.0, 2.0, 3.0}, {}}});
  }  // not committed: a failed run
  EXPECT_EQ(std::filesystem::file_size(file), size);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(scratch.path()), {}), 1);  // no temporary left
}

}  // namespace
}  // namespace dualcap::master
