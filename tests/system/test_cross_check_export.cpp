// dualcap export-cross-check: the capture system's units in the FMI Cross-Check layout, checked
// as an importer would use them: the tree and the file names, the size limits, the .opt keys,
// the CSV form, then each unit run alone from its _in.csv through `dualcap simulate` with the
// .opt's settings against its _ref.csv, and the reference against the coupled Case 3 run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/input/input_table.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master::testing {
namespace {
// Apart from the names of the files this one is batched with (unity build).
namespace cross_check_export {

namespace fs = std::filesystem;

constexpr std::uintmax_t kCsvLimit = 1024 * 1024;
constexpr std::uintmax_t kFmuLimit = 10 * 1024 * 1024;
// The unit alone on its _in.csv must give its _ref.csv bit for bit: the table's rows are the
// communication points, where linear interpolation returns the row itself.
constexpr double kResimulationTolerance = 0.0;
// The reference against the coupled run: the same inputs at every step, so the same numbers,
// unless a unit's first output row depends on its inputs at initialization (alone, it is
// initialised with the first step's values).
constexpr double kCoupledTolerance = 0.0;

struct Table {
  std::vector<std::string> names;  // after "time"
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
};

Table read_table(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string line;
  std::getline(in, line);
  Table table;
  std::vector<std::string> cells;
  EXPECT_TRUE(split_csv_line(line, cells)) << file;
  EXPECT_TRUE(line.starts_with("\"time\",")) << file << ": the header's first cell is \"time\", quoted";
  for (std::size_t c = 1; c < cells.size(); ++c) table.names.push_back(cells[c]);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    std::getline(row, cell, ',');
    table.times.push_back(std::stod(cell));
    std::vector<double> values;
    while (std::getline(row, cell, ',')) values.push_back(std::stod(cell));
    EXPECT_EQ(values.size(), table.names.size()) << file << " at t = " << table.times.back();
    table.rows.push_back(values);
  }
  return table;
}

std::map<std::string, std::string> read_opt(const fs::path& file) {
  std::map<std::string, std::string> keys;
  std::istringstream in(read_text(file));
  std::string line;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    auto value = line.substr(comma + 1);
    value.erase(0, value.find_first_not_of(' '));
    keys[line.substr(0, comma)] = value;
  }
  return keys;
}

// The largest |a - b| over matching rows and columns (by name); the tables must have the same
// times and columns.
double largest_deviation(const Table& a, const Table& b, std::string* where) {
  EXPECT_EQ(a.times, b.times);
  double worst = 0.0;
  for (std::size_t c = 0; c < a.names.size(); ++c) {
    const auto at = std::find(b.names.begin(), b.names.end(), a.names[c]);
    if (at == b.names.end()) {
      ADD_FAILURE() << a.names[c] << " missing";
      continue;
    }
    const auto bc = static_cast<std::size_t>(at - b.names.begin());
    for (std::size_t r = 0; r < std::min(a.rows.size(), b.rows.size()); ++r) {
      const double d = std::abs(a.rows[r][c] - b.rows[r][bc]);
      if (d > worst || std::isnan(d)) {
        worst = d;
        *where = a.names[c] + " at t = " + std::to_string(a.times[r]);
      }
    }
  }
  return worst;
}

class CrossCheckExport : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_regular_file(CAPTURE_SSP)) GTEST_SKIP() << CAPTURE_SSP << " is not built yet (target capture_ssp)";
  }
  ProcessResult dualcap(const std::vector<std::string>& words) {
    return run_dualcap(words, tmp_.path(), capture_.path());
  }
  std::string version() {
    const auto r = dualcap({"--version"});
    EXPECT_EQ(r.exit_code, 0);
    auto text = r.out.substr(std::string("dualcap ").size());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
  }

  ScratchDir tmp_{"tmp"};
  ScratchDir capture_{"capture"};
  ScratchDir out_{"cross-check"};
};

TEST_F(CrossCheckExport, WritesTheLayoutAndEachUnitAloneReproducesItsReference) {
  const auto r = dualcap({"export-cross-check", out_.path().string(), "--system", CAPTURE_SSP});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  const fs::path root = out_.path() / "fmus" / "2.0" / "cs" / "linux64" / "dualcap" / version();
  ASSERT_TRUE(fs::is_directory(root)) << r.out;

  std::set<std::string> units;
  for (const auto& entry : fs::directory_iterator(root)) units.insert(entry.path().filename().string());
  EXPECT_EQ(units, (std::set<std::string>{"CaptureController", "DualArmPlant", "ImpactContact"}));

  // The coupled Case 3 run, every output of every component, for the references' comparison.
  auto first_opt = read_opt(root / "DualArmPlant" / "DualArmPlant_ref.opt");
  const fs::path coupled_csv = out_.path() / "coupled.csv";
  const auto c = dualcap({"simulate", CAPTURE_SSP, "--start", first_opt["StartTime"], "--stop", first_opt["StopTime"],
                          "--step", first_opt["StepSize"], "--output-interval", first_opt["OutputIntervalLength"],
                          "--output", coupled_csv.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const Table coupled = read_table(coupled_csv);
  const std::map<std::string, std::string> component{
      {"DualArmPlant", "plant"}, {"ImpactContact", "contact"}, {"CaptureController", "controller"}};

  for (const auto& unit : units) {
    SCOPED_TRACE(unit);
    const fs::path folder = root / unit;
    std::set<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
      files.insert(entry.path().filename().string());
      const auto size = fs::file_size(entry.path());
      const bool fmu = entry.path().extension() == ".fmu";
      EXPECT_LE(size, fmu ? kFmuLimit : kCsvLimit) << entry.path();
      EXPECT_GT(size, 0u) << entry.path();
      std::printf("%s: %ju bytes\n", entry.path().filename().string().c_str(), size);
    }
    EXPECT_EQ(files, (std::set<std::string>{unit + ".fmu", unit + "_in.csv", unit + "_ref.csv", unit + "_ref.opt",
                                            "ReadMe.md"}));

    auto opt = read_opt(folder / (unit + "_ref.opt"));
    for (const char* key : {"StartTime", "StopTime", "StepSize", "RelTol"}) {
      ASSERT_TRUE(opt.contains(key)) << key;
      EXPECT_NO_THROW((void)std::stod(opt[key])) << key << " = " << opt[key];
    }
    const double start = std::stod(opt["StartTime"]), stop = std::stod(opt["StopTime"]);
    const double step = std::stod(opt["StepSize"]);
    EXPECT_GT(step, 0.0) << "a fixed communication step";
    EXPECT_GT(stop, start);

    // The CSV form: quoted names of the model's inputs (all of them) and outputs, times from
    // StartTime to StopTime.
    const auto fmu = Fmu::load(folder / (unit + ".fmu"));
    std::vector<std::string> inputs, outputs;
    for (const auto& v : fmu->model().variables) {
      if (v.causality == model::Causality::Input) inputs.push_back(v.name);
    }
    for (const auto& o : fmu->model().model_structure.outputs) {
      outputs.push_back(fmu->model().variables[o.variable].name);
    }
    const Table in = read_table(folder / (unit + "_in.csv"));
    const Table ref = read_table(folder / (unit + "_ref.csv"));
    EXPECT_EQ(in.names, inputs);
    EXPECT_EQ(ref.names, outputs);
    ASSERT_FALSE(ref.times.empty());
    EXPECT_EQ(ref.times.front(), start);
    EXPECT_EQ(ref.times.back(), stop);
    EXPECT_EQ(in.times.front(), start);
    EXPECT_EQ(in.times.back(), stop);
    EXPECT_NE(read_text(folder / "ReadMe.md").find("dualcap simulate " + unit + ".fmu --input " + unit + "_in.csv"),
              std::string::npos);

    // The unit alone, as an importer runs it from the .opt.
    const fs::path out = out_.path() / (unit + "_out.csv");
    const auto s = dualcap({"simulate", (folder / (unit + ".fmu")).string(), "--input",
                            (folder / (unit + "_in.csv")).string(), "--start", opt["StartTime"], "--stop",
                            opt["StopTime"], "--step", opt["StepSize"], "--output-interval",
                            opt["OutputIntervalLength"], "--tolerance", opt["RelTol"], "--output", out.string()});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    std::string where;
    const double alone = largest_deviation(ref, read_table(out), &where);
    std::printf("%s alone from %s_in.csv against %s_ref.csv: largest deviation %.17g%s\n", unit.c_str(), unit.c_str(),
                unit.c_str(), alone, where.empty() ? "" : (" (" + where + ")").c_str());
    EXPECT_LE(alone, kResimulationTolerance) << where;

    // The reference against the unit's outputs in the coupled run.
    Table coupled_unit = coupled;
    for (auto& name : coupled_unit.names) {
      const std::string prefix = component.at(unit) + ".";
      name = name.starts_with(prefix) ? name.substr(prefix.size()) : "";
    }
    where.clear();
    const double against_coupled = largest_deviation(ref, coupled_unit, &where);
    std::printf("%s_ref.csv against the coupled run: largest deviation %.17g%s\n", unit.c_str(), against_coupled,
                where.empty() ? "" : (" (" + where + ")").c_str());
    EXPECT_LE(against_coupled, kCoupledTolerance) << where;
  }
}

TEST_F(CrossCheckExport, RefusesAnExistingLayoutUnlessForcedAndAMissingDirectory) {
  const auto none = dualcap({"export-cross-check"});
  EXPECT_EQ(none.exit_code, 2) << none.err;

  const auto first = dualcap({"export-cross-check", out_.path().string(), "--system", CAPTURE_SSP, "--stop", "0.05"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const fs::path opt = out_.path() / "fmus" / "2.0" / "cs" / "linux64" / "dualcap" / version() / "ImpactContact" /
                       "ImpactContact_ref.opt";
  const std::string before = read_text(opt);

  const auto again = dualcap({"export-cross-check", out_.path().string(), "--system", CAPTURE_SSP, "--stop", "0.1"});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(opt), before) << "a refused export changes nothing";

  const auto forced =
      dualcap({"export-cross-check", out_.path().string(), "--system", CAPTURE_SSP, "--stop", "0.1", "--force"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(read_text(opt).find("StopTime, 0.1"), std::string::npos) << read_text(opt);

  // References too dense for 1 MB (every step, 45 plant outputs): refused once computed, before
  // the first file is written.
  const fs::path fresh = out_.path() / "dense";
  const auto dense =
      dualcap({"export-cross-check", fresh.string(), "--system", CAPTURE_SSP, "--output-interval", "0.001"});
  EXPECT_EQ(dense.exit_code, 2);
  EXPECT_NE(dense.err.find("DualArmPlant_ref.csv would be"), std::string::npos) << dense.err;
  EXPECT_FALSE(fs::exists(fresh)) << "nothing written";

  // Too long a run for 1 MB of inputs: refused before it runs, nothing replaced.
  const auto big =
      dualcap({"export-cross-check", out_.path().string(), "--system", CAPTURE_SSP, "--stop", "30", "--force"});
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_NE(big.err.find("1 MB"), std::string::npos) << big.err;
  EXPECT_NE(read_text(opt).find("StopTime, 0.1"), std::string::npos);
}

}  // namespace cross_check_export
}  // namespace
}  // namespace dualcap::master::testing
