// dualcap simulate on systems, as a user runs it: .ssd in place and .ssp archives, --set and
// --variables with component.variable, the algorithm flags, and the refusals with their exit
// status, leaving no temporary files behind.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/expect_error.hpp"
#include "support/run_process.hpp"
#include "support/system_files.hpp"
#include "support/zip_builder.hpp"

namespace dualcap::master::testing {
namespace {

const std::string kRealFeedthroughPorts = connectors({connector("real_in", "input"), connector("real_out", "output")});

std::string loop_system() {
  return ssd(inline_reals({{"ode.k", 2.0}, {"ode.c", 0.0}}) + "<ssd:Elements>\n" +
                 component("ode", "coupled_dahlquist", ode_ports()) + component("ft", "feedthrough", kRealFeedthroughPorts) +
                 "</ssd:Elements>\n<ssd:Connections>\n" + connection("ode", "x", "ft", "real_in") +
                 connection("ft", "real_out", "ode", "u") + "</ssd:Connections>\n",
             "<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.5\"/>\n");
}

// Rows of a results CSV as numbers (after the header).
std::vector<std::vector<double>> rows_of(const std::string& csv, std::string* header = nullptr) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  if (header != nullptr) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class SystemCli : public ::testing::Test {
 protected:
  SystemCli() : folder_({"feedthrough", "coupled_dahlquist"}, "system-cli") {}
  ProcessResult dualcap(const std::vector<std::string>& words) { return run_dualcap(words, tmp_.path(), capture_.path()); }
  void TearDown() override { EXPECT_TRUE(tmp_.empty()) << "left in TMPDIR:\n" << tmp_.listing(); }

  SystemFolder folder_;
  ScratchDir tmp_{"tmp"};
  ScratchDir capture_{"capture"};
};

TEST_F(SystemCli, SimulatesAnSsdWithSetAndVariables) {
  const auto ssd_file = folder_.write(loop_system());
  const auto out = folder_.path() / "out.csv";
  const auto r = dualcap({"simulate", ssd_file.string(), "--set", "ode.k=3", "--variables", "ode.x", "ft.real_out",
                          "--step", "0.05", "--output", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = rows_of(read_text(out), &header);
  EXPECT_EQ(header, "\"time\",\"ode.x\",\"ft.real_out\"");
  ASSERT_EQ(rows.size(), 11u) << "stopTime 0.5 from the .ssd, step 0.05";
  for (const auto& row : rows) EXPECT_NEAR(row[1], std::exp(-3.0 * row[0]), 1e-14) << "k from --set over the binding";
}

TEST_F(SystemCli, ParametersFileGoesOverTheBindingsAndSetOverBoth) {
  const auto ssd_file = folder_.write(loop_system());
  const auto parameters = folder_.write(parameter_set({{"ode.k", 4.0}, {"ft.real_offset", 0.0}}), "k4.ssv");
  for (const auto& [extra, k] : std::vector<std::pair<std::vector<std::string>, double>>{
           {{}, 4.0}, {{"--set", "ode.k=5"}, 5.0}}) {
    std::vector<std::string> words{"simulate", ssd_file.string(), "--parameters", parameters.string(),
                                   "--variables", "ode.x", "--step", "0.1"};
    words.insert(words.end(), extra.begin(), extra.end());
    const auto r = dualcap(words);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = rows_of(r.out);
    ASSERT_EQ(rows.size(), 6u);
    for (const auto& row : rows) EXPECT_NEAR(row[1], std::exp(-k * row[0]), 1e-14) << "k = " << k;
  }
  const auto missing = folder_.write(parameter_set({{"ode.kk", 4.0}}), "typo.ssv");
  const auto r = dualcap({"simulate", ssd_file.string(), "--parameters", missing.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains_all(r.err, {"typo.ssv:4: parameter \"ode.kk\": component \"ode\" has no variable \"kk\""})) << r.err;
}

TEST_F(SystemCli, SimulatesAnSspArchiveAndRemovesWhatItUnpacked) {
  const auto ssp = folder_.path() / "loop.ssp";
  ZipBuilder(ssp)
      .file("SystemStructure.ssd", loop_system())
      .directory("resources/")
      .file_from("resources/coupled_dahlquist.fmu", folder_.path() / "resources" / "coupled_dahlquist.fmu")
      .file_from("resources/feedthrough.fmu", folder_.path() / "resources" / "feedthrough.fmu")
      .close();
  const auto r = dualcap({"simulate", ssp.string(), "--variables", "ode.x", "--step", "0.1", "--algorithm", "jacobi"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_NEAR(rows.back()[1], std::exp(-2.0 * 0.5), 1e-14);
}

TEST_F(SystemCli, RefusesUnsafeArchivesAndBadDescriptionsWithExitOne) {
  const auto ssp = folder_.path() / "evil.ssp";
  ZipBuilder(ssp).file("SystemStructure.ssd", loop_system()).file("../escape.fmu", "x").close();
  auto r = dualcap({"simulate", ssp.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains_all(r.err, {"refusing archive entry \"../escape.fmu\"", "contains a \"..\" component"})) << r.err;

  const auto empty = folder_.path() / "empty.ssp";
  ZipBuilder(empty).file("readme.txt", "no description").close();
  r = dualcap({"simulate", empty.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains_all(r.err, {"no SystemStructure.ssd at the root of the archive"})) << r.err;

  const auto loop = folder_.write(ssd("<ssd:Elements>\n" + component("a", "feedthrough", kRealFeedthroughPorts) +
                                      component("b", "feedthrough", kRealFeedthroughPorts) + "</ssd:Elements>\n" +
                                      "<ssd:Connections>\n" + connection("a", "real_out", "b", "real_in") +
                                      connection("b", "real_out", "a", "real_in") + "</ssd:Connections>\n"),
                                  "loop.ssd");
  r = dualcap({"simulate", loop.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains_all(r.err, {"loop.ssd:", "algebraic loop", "a.real_out -> b.real_in -> b.real_out -> a.real_in"}))
      << r.err;
}

TEST_F(SystemCli, RefusesBadFlagsWithExitTwo) {
  const auto ssd_file = folder_.write(loop_system()).string();
  struct Case {
    std::vector<std::string> words;
    const char* expected;
  };
  const std::vector<Case> cases{
      {{"--algorithm", "newton"}, "--algorithm: \"newton\" is not gauss-seidel or jacobi"},
      {{"--refine-step", "0.01"}, "--refine-while SIGNAL and --refine-step H go together"},
      {{"--refine-while", "ode.x", "--refine-step", "0.001"}, "the signal is Real, not Boolean"},
      // A refinement step no finer than the step would silently refine nothing.
      {{"--refine-while", "ode.x", "--refine-step", "0.01"}, "--refine-step 0.01 is not finer than the communication step 0.01"},
      {{"--refine-while", "ode.x", "--refine-step", "0.1"}, "--refine-step 0.1 is not finer than the communication step"},
      {{"--input", "in.csv"}, "--input drives the inputs of a single FMU"},
      {{"--set", "ode.nope=1"}, "--set ode.nope: component \"ode\""},
      {{"--set", "ft.real_in=1"}, "the input is driven by ode.x"},
      {{"--variables", "ft.nope"}, "--variables: no variable \"ft.nope\""},
      {{"--step", "fast"}, "--step: \"fast\" is not a finite number"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> words{"simulate", ssd_file};
    words.insert(words.end(), c.words.begin(), c.words.end());
    const auto r = dualcap(words);
    EXPECT_EQ(r.exit_code, 2) << c.expected << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  const auto r = dualcap({"simulate", (folder_.path() / "resources" / "feedthrough.fmu").string(), "--algorithm", "jacobi"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--algorithm applies to systems (.ssd/.ssp), not to a single FMU"), std::string::npos) << r.err;
}

TEST_F(SystemCli, InfoLevelTellsTheSteppingOrder) {
  const auto ssd_file = folder_.write(loop_system()).string();
  const auto r = dualcap({"simulate", ssd_file, "--log-level", "info", "--variables", "ode.x"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("gauss-seidel, stepping order ft, ode"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dualcap::master::testing

namespace dualcap::master::testing {
namespace {

// --tolerance reaches fmi2SetupExperiment (toleranceDefined) of a single FMU and of every unit of
// a system: the plant FMU then integrates to it instead of its DefaultExperiment's 1e-8.
TEST_F(SystemCli, ToleranceIsHandedToSetupExperiment) {
  if (!std::filesystem::is_regular_file(CAPTURE_SSP)) GTEST_SKIP() << CAPTURE_SSP << " is not built yet";
  const std::string plant_fmu = (std::filesystem::path(CAPTURE_SSP).parent_path() / "fmus" / "DualArmPlant.fmu").string();
  // The plant alone is driven by constant torques and a tip force (free drift is integrated to
  // round-off at any tolerance); the system runs Case 3 through its first impact (0.18 s).
  const auto run = [&](const std::string& file, const std::string& variable, const char* tolerance) {
    std::vector<std::string> words{"simulate", file, "--stop", "0.3", "--step", "0.001", "--variables", variable};
    if (file == plant_fmu) words.insert(words.end(), {"--set", "arm1.tau[2]=0.3", "--set", "tip1.fx=2"});
    if (tolerance != nullptr) {
      words.emplace_back("--tolerance");
      words.emplace_back(tolerance);
    }
    const auto r = dualcap(words);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  };
  for (const auto& [file, variable] : {std::pair{plant_fmu, std::string("arm1.q[2]")},
                                       std::pair{std::string(CAPTURE_SSP), std::string("plant.arm1.q[2]")}}) {
    const std::string loose = run(file, variable, "1e-1"), tight = run(file, variable, "1e-11");
    EXPECT_TRUE(loose != tight) << file << ": the tolerance changes nothing";
    EXPECT_TRUE(tight == run(file, variable, "1e-11")) << file;
    EXPECT_TRUE(run(file, variable, nullptr) == run(file, variable, "1e-8")) << file << ": not the DefaultExperiment's";
  }
  for (const char* bad : {"0", "-1e-6", "inf", "x"}) {
    const auto r = dualcap({"simulate", plant_fmu, "--tolerance", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;
  }
}

// A physical parameter declared by two units under one name: a --set of one copy is warned about,
// naming every copy; the defaults agree and say nothing.
TEST_F(SystemCli, CopiesOfOneParameterThatDisagreeAreWarnedAbout) {
  if (!std::filesystem::is_regular_file(CAPTURE_SSP)) GTEST_SKIP() << CAPTURE_SSP << " is not built yet";
  const std::vector<std::string> base{"simulate", CAPTURE_SSP, "--stop", "0.01", "--variables", "plant.base.x"};
  const auto quiet = dualcap(base);
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("disagree"), std::string::npos) << quiet.err;
  std::vector<std::string> one_copy = base;
  one_copy.insert(one_copy.end(), {"--set", "plant.arm1.link3.length=0.07"});
  const auto warned = dualcap(one_copy);
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning: the copies of arm1.link3.length disagree (plant.arm1.link3.length = 0.07, "
                            "controller.arm1.link3.length = 0.0619)"),
            std::string::npos)
      << warned.err;
  std::vector<std::string> both = one_copy;
  both.insert(both.end(), {"--set", "controller.arm1.link3.length=0.07"});
  EXPECT_EQ(dualcap(both).err.find("disagree"), std::string::npos);
}

}  // namespace
}  // namespace dualcap::master::testing
