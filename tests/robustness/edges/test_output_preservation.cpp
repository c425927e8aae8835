// An existing file is never destroyed by a run that is refused or fails. The property: for every
// command, a run that fails its argument checks leaves every file in its output paths (and
// everything else in the folder it runs in) byte for byte as it was, and no temporary beside
// them. Plus: an output that names a file the run reads (an input, a system's FMU or parameter
// set) is refused; a failed run keeps its rows beside the earlier result, which stays; a case
// folder changes as one unit; devices and FIFOs are written, not replaced, and links followed;
// `merge` never rewrites its shards and writes sweep.json beside OUT.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include "edge_support.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::edges {
namespace {

using master::testing::read_text;
using master::testing::ScratchDir;
using master::testing::write_text;

// Stand-ins for the inputs, replaced when the case is run.
const std::string kPlant = "@PLANT";  // DualArmPlant.fmu
const std::string kSsp = "@SSP";      // capture.ssp
const std::string kDahlquist = "@DAHLQUIST";

struct RefusedRun {
  std::string label;
  std::vector<std::string> arguments;  // run in a folder that holds `outputs` beforehand
  std::vector<std::string> outputs;    // pre-existing files the command would write
  int exit_code = 2;
};

const std::vector<std::string> kCaseFiles{"c3/trajectory.csv", "c3/summary.json", "c3/case.json", "c3/snapshots.png",
                                          "c3/angular_velocity.png", "c3/animation.gif"};
const std::vector<std::string> kSweepFiles{"sw/sweep.json", "sw/outcome_maps.png"};
const std::vector<std::string> kMergeFiles{"out/merged.csv", "out/sweep.json"};
const std::vector<std::string> kNoOutputs{};

std::vector<RefusedRun> refused_runs() {
  return {
      // simulate, a single FMU (the first example and its variants)
      {"simulate stop -1", {"simulate", kPlant, "--stop", "-1", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate step 0", {"simulate", kPlant, "--step", "0", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate bad set", {"simulate", kPlant, "--set", "no.such=1", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate set out of range", {"simulate", kPlant, "--set", "base.mass=1e400", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate start after stop", {"simulate", kPlant, "--start", "100", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate too many steps", {"simulate", kDahlquist, "--step", "1e-9", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate step longer than run", {"simulate", kDahlquist, "--step", "5", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate bad output interval", {"simulate", kDahlquist, "--output-interval", "0.015", "--output", "keep.csv"}, {"keep.csv"}},
      {"simulate output is the input", {"simulate", kDahlquist, "--input", "table.csv", "--output", "table.csv"}, {"table.csv"}},
      {"simulate output is the FMU", {"simulate", "copy.fmu", "--output", "copy.fmu"}, {"copy.fmu"}},
      // simulate, a system
      {"system stop -1", {"simulate", kSsp, "--stop", "-1", "--output", "keep.csv"}, {"keep.csv"}},
      {"system step 0", {"simulate", kSsp, "--step", "0", "--output", "keep.csv"}, {"keep.csv"}},
      {"system bad set", {"simulate", kSsp, "--set", "plant.no_such=1", "--output", "keep.csv"}, {"keep.csv"}},
      {"system parameter refused", {"simulate", kSsp, "--stop", "0.01", "--set", "plant.base.mass=-1", "--output", "keep.csv"},
       {"keep.csv"}, 1},
      {"system coarse refinement",
       {"simulate", kSsp, "--refine-while", "contact.in_contact1", "--refine-step", "0.01", "--output", "keep.csv"}, {"keep.csv"}},
      {"system output is the parameters", {"simulate", kSsp, "--parameters", "p.ssv", "--output", "p.ssv"}, {"p.ssv"}},
      {"system output is a component FMU",
       {"simulate", "sys/SystemStructure.ssd", "--stop", "0.01", "--output", "sys/resources/DualArmPlant.fmu"},
       {"sys/resources/DualArmPlant.fmu"}},
      {"system output is a bound parameter set",
       {"simulate", "sys/SystemStructure.ssd", "--stop", "0.01", "--output", "sys/resources/../resources/case3.ssv"},
       {"sys/resources/case3.ssv"}},
      // case
      {"case step beyond end", {"case", "3", "--out", "c3", "--engine", "direct", "--set", "run.end_time=1", "--set", "run.step=2"}, kCaseFiles},
      {"case too many steps", {"case", "3", "--out", "c3", "--engine", "direct", "--set", "run.step=1e-9"}, kCaseFiles},
      {"case output interval", {"case", "3", "--out", "c3", "--engine", "direct", "--output-interval", "0.0015"}, kCaseFiles},
      {"case set out of range", {"case", "3", "--out", "c3", "--set", "base.mass=1e400"}, kCaseFiles},
      {"case angle out of range", {"case", "3", "--out", "c3", "--engine", "direct", "--set", "controller.control.tracking_angle=1e308"},
       kCaseFiles},
      {"case bad system", {"case", "3", "--out", "c3", "--system", "broken.ssd"}, kCaseFiles, 1},
      {"case unknown case", {"case", "4", "--out", "c3"}, kCaseFiles},
      // sweep
      {"sweep jobs abc", {"sweep", "--out", "sw", "--jobs", "abc"}, kSweepFiles},
      {"sweep max runs 0", {"sweep", "--out", "sw", "--max-runs", "0"}, kSweepFiles},
      {"sweep per cell beyond the limit", {"sweep", "--out", "sw", "--per-cell", "1000000000000", "--dist", "start.dist", "--max-runs", "2"},
       kSweepFiles},
      {"sweep monte carlo beyond the limit",
       {"sweep", "--out", "sw", "--monte-carlo", "18446744073709551615", "--dist", "start.dist", "--max-runs", "1"}, kSweepFiles},
      {"sweep alias twice in a grid", {"sweep", "--out", "sw", "--grid", "alias_twice.grid"}, kSweepFiles},
      {"sweep step beyond end", {"sweep", "--out", "sw", "--engine", "direct", "--set", "run.end_time=1", "--set", "run.step=2"}, kSweepFiles},
      {"sweep bad system", {"sweep", "--out", "sw", "--system", "broken.ssd", "--grid", "small.grid", "--progress", "none"},
       kSweepFiles, 1},
      {"sweep resume without sweep.csv's manifest",
       {"sweep", "--out", "sw", "--resume", "--engine", "direct", "--grid", "small.grid"}, {"sw/sweep.csv", "sw/outcome_maps.png"}},
      // merge
      {"merge into a shard", {"merge", "a/sweep.csv", "a/sweep.csv", "b/sweep.csv", "--no-figures"}, kMergeFiles},
      {"merge into a shard's folder", {"merge", "a/merged.csv", "a/sweep.csv", "b/sweep.csv", "--no-figures"}, kMergeFiles},
      {"merge with runs missing", {"merge", "out/merged.csv", "a/sweep.csv", "b/sweep.csv", "--no-figures", "--expect", "3"},
       kMergeFiles},
      {"merge expect abc", {"merge", "out/merged.csv", "a/sweep.csv", "b/sweep.csv", "--expect", "abc"}, kMergeFiles},
      // reproduce
      {"reproduce grid without V_h", {"reproduce", "--out", "rp", "--grid", "no_vh.grid", "--no-figures"}, {"rp/REPRODUCTION.md"}},
      {"reproduce jobs 0", {"reproduce", "--out", "rp", "--jobs", "0"}, {"rp/REPRODUCTION.md"}},
      {"reproduce unknown variant", {"reproduce", "--out", "rp", "--variants", "no_such"}, {"rp/REPRODUCTION.md"}},
      {"reproduce draws beyond the limit", {"reproduce", "--out", "rp", "--draws", "1000000"}, {"rp/REPRODUCTION.md"}},
      {"case alias and name together", {"case", "3", "--out", "c3", "--set", "V_h=0.1", "--set", "plant.init.approach_speed=0.2"},
       kCaseFiles},
      // the commands without result files: nothing appears in the folder they run in
      {"info missing file", {"info", "missing.fmu"}, kNoOutputs, 1},
      {"demo unknown case", {"demo", "--case", "5"}, kNoOutputs},
      {"demo step beyond end", {"demo", "--step", "2", "--end", "1"}, kNoOutputs},
      {"accuracy unknown case", {"accuracy", "--case", "9"}, kNoOutputs},
      {"bench bad repeat", {"bench", "--repeat", "abc"}, kNoOutputs},
  };
}

class RefusedRunsKeepFiles : public ::testing::TestWithParam<RefusedRun> {
 protected:
  // The inputs every case may name, and a few small files (shards, grids) they read.
  void prepare(const std::filesystem::path& dir, const RefusedRun& c) {
    std::filesystem::copy_file(DUALCAP_DAHLQUIST_FMU, dir / "copy.fmu");
    write_text(dir / "table.csv", "time,u\n0,1\n1,2\n");
    write_text(dir / "p.ssv", "not really a parameter set\n");
    write_text(dir / "broken.ssd", "not a system structure\n");
    write_text(dir / "small.grid", "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
    write_text(dir / "no_vh.grid", "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 7\n");
    write_text(dir / "alias_twice.grid", "V_h = 0.1, 0.2\nplant.init.approach_speed = 0.1\n");
    write_text(dir / "start.dist", "plant.init.target.dx = uniform 0.008 0.012\n");
    // The unpacked capture system, for the cases that name its files (7 MB: only those).
    const bool names_system = std::any_of(c.arguments.begin(), c.arguments.end(),
                                          [](const std::string& a) { return a.starts_with("sys/"); });
    if (names_system) std::filesystem::copy(DUALCAP_CAPTURE_DIR, dir / "sys", std::filesystem::copy_options::recursive);
    const std::string manifest = "{\n  \"format\": \"dualcap sweep 1\",\n  \"total_runs\": 3,\n  \"shard\": \"K/2\"\n}\n";
    std::filesystem::create_directories(dir / "a");
    std::filesystem::create_directories(dir / "b");
    write_text(dir / "a/sweep.csv", "run_id,x\n0,1\n");
    write_text(dir / "b/sweep.csv", "run_id,x\n1,2\n");
    write_text(dir / "a/sweep.json", std::string(manifest).replace(manifest.find('K'), 1, "1"));
    write_text(dir / "b/sweep.json", std::string(manifest).replace(manifest.find('K'), 1, "2"));
  }

  std::vector<std::string> resolved(std::vector<std::string> arguments) {
    for (auto& a : arguments) {
      if (a == kPlant) a = DUALCAP_PLANT_FMU;
      if (a == kSsp) a = DUALCAP_CAPTURE_SSP;
      if (a == kDahlquist) a = DUALCAP_DAHLQUIST_FMU;
    }
    return arguments;
  }

  ScratchDir work_{"keep-work"};
  ScratchDir tmp_{"keep-tmp"};
  ScratchDir capture_{"keep-capture"};
};

TEST_P(RefusedRunsKeepFiles, EveryFileInTheOutputPathsIsByteIdentical) {
  const RefusedRun& c = GetParam();
  const auto dir = work_.path();
  prepare(dir, c);
  for (const std::string& output : c.outputs) {
    std::filesystem::create_directories((dir / output).parent_path());
    if (!std::filesystem::exists(dir / output)) write_text(dir / output, "precious " + output + "\n");
  }
  const Snapshot before = snapshot(dir);
  const Result r = run_dualcap(resolved(c.arguments), dir, tmp_.path(), capture_.path());
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
  const Snapshot after = snapshot(dir);
  EXPECT_TRUE(before == after) << "the refused run changed its folder:\n" << differences(before, after) << r.err;
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

std::string case_name(const ::testing::TestParamInfo<RefusedRun>& info) {
  std::string name;
  for (char c : info.param.label) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllCommands, RefusedRunsKeepFiles, ::testing::ValuesIn(refused_runs()), case_name);

// The property covers every command of the table (but the internal sweep-child).
TEST(RefusedRunsKeepFiles, CoverEveryCommand) {
  std::set<std::string> covered;
  for (const auto& c : refused_runs()) covered.insert(c.arguments.front());
  for (const char* command : {"info", "simulate", "demo", "accuracy", "case", "sweep", "reproduce", "merge", "bench"}) {
    EXPECT_TRUE(covered.contains(command)) << command;
  }
}

class Outputs : public ::testing::Test {
 protected:
  Result dualcap(const std::vector<std::string>& arguments) {
    return run_dualcap(arguments, work_.path(), tmp_.path(), capture_.path());
  }
  ScratchDir work_{"outputs-work"};
  ScratchDir tmp_{"outputs-tmp"};
  ScratchDir capture_{"outputs-capture"};
};

TEST_F(Outputs, AnOutputThatNamesTheInputIsRefusedWithTheReason) {
  write_text(work_.path() / "table.csv", "time,u\n0,1\n");
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--input", "table.csv", "--output", "./table.csv"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--output ./table.csv is the input table.csv"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(work_.path() / "table.csv"), "time,u\n0,1\n");
}

TEST_F(Outputs, ASuccessfulRunReplacesTheFileWholeAndLeavesNoTemporary) {
  write_text(work_.path() / "out.csv", "an older, much longer result that must not shine through\n");
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--output", "out.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(work_.path() / "out.csv");
  EXPECT_TRUE(csv.starts_with("\"time\",\"x\"\n")) << csv.substr(0, 80);
  EXPECT_EQ(csv.find("older"), std::string::npos);
  EXPECT_TRUE(leftovers(work_.path()).empty());
}

// A run that fails along the way (the target's spin makes the energy infinite at once) leaves
// the earlier result as it was; its rows go beside it, and the message says where.
TEST_F(Outputs, AFailedRunLeavesTheEarlierResultAndKeepsItsRowsBeside) {
  write_text(work_.path() / "keep.csv", "a good earlier result\n");
  const Result r = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.1", "--set", "plant.init.target.omega=1e308", "--output",
                            "keep.csv"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(read_text(work_.path() / "keep.csv"), "a good earlier result\n");
  EXPECT_TRUE(read_text(work_.path() / "keep.failed.csv").starts_with("\"time\","));
  EXPECT_NE(r.err.find("the rows up to the failure are in keep.failed.csv, and keep.csv is left as it was"), std::string::npos)
      << r.err;
  EXPECT_TRUE(leftovers(work_.path()).empty());
}

// The same for a MATLAB result: the earlier .mat stays, the failed run's rows go to .failed.mat.
TEST_F(Outputs, AFailedRunLeavesTheEarlierMatFileAndKeepsItsRowsBeside) {
  write_text(work_.path() / "keep.mat", "a good earlier result\n");
  const Result r = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.1", "--set", "plant.init.target.omega=1e308", "--output",
                            "keep.mat"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(read_text(work_.path() / "keep.mat"), "a good earlier result\n");
  EXPECT_TRUE(read_text(work_.path() / "keep.failed.mat").starts_with("MATLAB 5.0 MAT-file"));
  EXPECT_NE(r.err.find("the rows up to the failure are in keep.failed.mat, and keep.mat is left as it was"), std::string::npos)
      << r.err;
  EXPECT_TRUE(leftovers(work_.path()).empty());
}

// A case folder is one unit: a case whose integrator gives up at t = 8.9 s leaves the earlier
// run's files (and figures) as they were, with its trajectory beside them; the next good run
// replaces the files and removes what belonged to earlier runs.
TEST_F(Outputs, ACaseFolderChangesAsOneUnit) {
  const auto dir = work_.path() / "c3";
  std::filesystem::create_directories(dir);
  for (const char* name : {"trajectory.csv", "trajectory.mat", "summary.json", "case.json", "snapshots.png"}) {
    write_text(dir / name, "earlier\n");
  }
  const Snapshot before = snapshot(dir);
  const Result failed = dualcap({"case", "3", "--out", "c3", "--no-figures", "--set", "plant.solver.max_steps=20"});
  EXPECT_EQ(failed.exit_code, 1) << failed.err;
  EXPECT_NE(failed.err.find("the trajectory up to the failure is in c3/trajectory.failed.csv, and the earlier results in c3 are "
                            "left as they were"),
            std::string::npos)
      << failed.err;
  Snapshot after = snapshot(dir);
  EXPECT_TRUE(after.erase("trajectory.failed.csv") == 1 && after.erase("trajectory.failed.mat") == 1 &&
              after.erase("case.failed.json") == 1)
      << differences(before, after);
  EXPECT_TRUE(before == after) << differences(before, after);

  const Result good = dualcap({"case", "3", "--out", "c3", "--no-figures", "--set", "run.end_time=0.5"});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"trajectory.csv", "trajectory.mat", "summary.json", "case.json"}));
  EXPECT_NE(read_text(dir / "summary.json"), "earlier\n");
}

// A FIFO (as a device such as /dev/null) is written, not replaced by a regular file: its reader
// gets the results and it is still a FIFO afterwards.
TEST_F(Outputs, AFifoIsWrittenNotReplaced) {
  const auto fifo = work_.path() / "results.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--output", "results.fifo"});
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(received.starts_with("\"time\",\"x\"\n")) << received.substr(0, 80);
  EXPECT_EQ(std::filesystem::status(fifo).type(), std::filesystem::file_type::fifo);
  EXPECT_TRUE(leftovers(work_.path()).empty());
}

// An output that is a symbolic link keeps its link; the file it names gets the results.
TEST_F(Outputs, AnOutputThatIsALinkKeepsTheLink) {
  std::filesystem::create_directories(work_.path() / "results");
  write_text(work_.path() / "results/real.csv", "earlier\n");
  std::filesystem::create_symlink("results/real.csv", work_.path() / "link.csv");
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--output", "link.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_symlink(work_.path() / "link.csv"));
  EXPECT_TRUE(read_text(work_.path() / "results/real.csv").starts_with("\"time\",\"x\"\n"));
  EXPECT_TRUE(leftovers(work_.path()).empty());
}

// The merge example: the shard's sweep.json stays 1/2 (so --resume on it still works),
// and what merge writes lands beside OUT, not in the folder it runs in.
TEST_F(Outputs, MergeWritesBesideOutAndNeverRewritesAShard) {
  const auto w = work_.path();
  const std::string grid = "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n";
  write_text(w / "two.grid", grid);
  for (const char* shard : {"1/2", "2/2"}) {
    const std::string out = std::string("s") + shard[0];
    const Result r = dualcap({"sweep", "--engine", "direct", "--grid", "two.grid", "--set", "run.end_time=0.3", "--shard", shard,
                              "--out", out, "--no-figures", "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string shard_manifest = read_text(w / "s1/sweep.json");
  ASSERT_NE(shard_manifest.find("\"shard\": \"1/2\""), std::string::npos);
  std::filesystem::create_directories(w / "run_here");
  const Result merged = run_dualcap({"merge", (w / "merged/all.csv").string(), (w / "s1/sweep.csv").string(),
                                     (w / "s2/sweep.csv").string(), "--no-figures"},
                                    w / "run_here", tmp_.path(), capture_.path());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_TRUE(std::filesystem::exists(w / "merged/sweep.json"));
  EXPECT_TRUE(std::filesystem::is_empty(w / "run_here"));
  EXPECT_EQ(read_text(w / "s1/sweep.json"), shard_manifest);
  // The shard still resumes: its sweep.json was not turned into 1/1.
  const Result resumed = dualcap({"sweep", "--engine", "direct", "--grid", "two.grid", "--set", "run.end_time=0.3", "--shard", "1/2",
                                  "--out", "s1", "--no-figures", "--progress", "none", "--resume"});
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  // Refused: OUT in a shard's folder (its sweep.json would be replaced).
  const Result into_shard = dualcap({"merge", "s1/all.csv", "s1/sweep.csv", "s2/sweep.csv", "--no-figures"});
  EXPECT_EQ(into_shard.exit_code, 2) << into_shard.err;
  EXPECT_NE(into_shard.err.find("whose sweep.json merge would replace"), std::string::npos) << into_shard.err;
  EXPECT_EQ(read_text(w / "s1/sweep.json"), shard_manifest);
}

}  // namespace
}  // namespace dualcap::edges
