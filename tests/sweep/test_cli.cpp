// `dualcap case`, `dualcap sweep` and `dualcap merge` run as a user runs them: the files they
// write, their figures (through /usr/bin/python3 and matplotlib), their refusals.
#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

#include "dualcap/scenario/direct_run.hpp"
#include "../support/mat_check.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

support::ProcessResult run_dualcap(const std::vector<std::string>& arguments, const std::filesystem::path& cwd,
                               const std::map<std::string, std::string>& environment = {}) {
  return support::run_process(DUALCAP_EXE, arguments, cwd, environment);
}

bool starts_with_bytes(const std::filesystem::path& file, const std::string& magic) {
  return std::filesystem::exists(file) && support::read_text(file).compare(0, magic.size(), magic) == 0;
}

const std::string kPng("\x89PNG\r\n\x1a\n", 8);

// The screen size and the number of images of a GIF file, from its block structure; frames is
// -1 when the blocks do not parse up to the trailer.
struct GifShape {
  int width = 0, height = 0, frames = -1;
};

GifShape gif_shape(const std::string& gif) {
  GifShape shape;
  if (gif.size() < 13 || gif.compare(0, 6, "GIF89a") != 0) return shape;
  const auto byte = [&](std::size_t at) { return at < gif.size() ? static_cast<unsigned char>(gif[at]) : 0u; };
  shape.width = static_cast<int>(byte(6) | byte(7) << 8);
  shape.height = static_cast<int>(byte(8) | byte(9) << 8);
  const auto colour_table = [&](unsigned packed) { return (packed & 0x80u) ? 3u << ((packed & 7u) + 1) : 0u; };
  std::size_t at = 13 + colour_table(byte(10));
  const auto skip_sub_blocks = [&] {
    while (at < gif.size() && byte(at) != 0) at += byte(at) + 1u;
    ++at;  // the terminating empty block
  };
  int images = 0;
  while (at < gif.size()) {
    const unsigned kind = byte(at++);
    if (kind == 0x3B) {  // trailer
      shape.frames = images;
      return shape;
    }
    if (kind == 0x21) {  // extension: its label, then sub-blocks
      ++at;
      skip_sub_blocks();
    } else if (kind == 0x2C) {  // image: descriptor, local colour table, LZW code size, data
      at += 9 + colour_table(byte(at + 8)) + 1;
      skip_sub_blocks();
      ++images;
    } else {
      return shape;
    }
  }
  return shape;
}

// The text after "key": up to the end of its line, without a trailing comma.
std::string json_field(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "(missing)";
  const auto begin = at + key.size() + 4;
  std::string value = json.substr(begin, json.find('\n', begin) - begin);
  if (!value.empty() && value.back() == ',') value.pop_back();
  return value;
}

}  // namespace

TEST(CaseCommand, WritesTrajectorySummaryAndFigures) {
  ScratchDir dir("case");
  const auto r = run_dualcap({"case", "3", "--out", "c3"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The outcome (through the FMUs, the default engine) is the one the in-process path gives for
  // Case 3, computed here independently of the command; the angular velocities to round-off.
  const scenario::RunSummary expected =
      scenario::run_direct(direct::Setup::paper(65.0, 7.0, 0.25), scenario::RunOptions{});
  const std::string summary = support::read_text(dir / "c3/summary.json");
  const std::string reference = scenario::to_json(expected);
  for (const char* exact : {"outcome", "reason", "decided_time", "capture_time", "end_time", "impacts"}) {
    EXPECT_EQ(json_field(summary, exact), json_field(reference, exact)) << exact;
  }
  for (const char* close : {"final_target_angular_velocity", "final_base_angular_velocity", "max_normal_force"}) {
    EXPECT_NEAR(std::stod(json_field(summary, close)), std::stod(json_field(reference, close)), 1e-9) << close;
  }
  EXPECT_EQ(json_field(support::read_text(dir / "c3/case.json"), "engine"), "\"fmu\"");
  EXPECT_NE(r.out.find(std::string(scenario::to_string(expected.verdict.outcome)) + " at t = "), std::string::npos) << r.out;
  const auto rows = support::lines_of(support::read_text(dir / "c3/trajectory.csv"));
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0].substr(0, 16), "\"time\",\"base.x\",");
  EXPECT_NE(support::read_text(dir / "c3/case.json").find("\"controller.control.speed_ratio\": 7,"), std::string::npos);
  if (!support::python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (python3-matplotlib)";
  EXPECT_TRUE(starts_with_bytes(dir / "c3/snapshots.png", kPng)) << r.err;
  EXPECT_TRUE(starts_with_bytes(dir / "c3/angular_velocity.png", kPng)) << r.err;
  // 150 frames (the default --frames; the trajectory has more rows), each one different from
  // the one before it (Pillow merges equal neighbours into one), at 5.0 x 4.2 in and 80 dpi.
  const GifShape gif = gif_shape(support::read_text(dir / "c3/animation.gif"));
  EXPECT_EQ(gif.frames, 150) << r.err;
  EXPECT_EQ(gif.width, 400);
  EXPECT_EQ(gif.height, 336);
}

TEST(CaseCommand, SetChangesTheRunAndBadNamesAreRefusedWithTheList) {
  ScratchDir dir("case");
  const auto r = run_dualcap({"case", "3", "--no-figures", "--set", "V_h=0.1", "--set", "run.end_time=0.3", "--set", "controller.capture.rule=0"},
                         dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // V_h = 0.1 m/s closes hand 2's gap of 0.0352 m at 0.35 s: no capture by 0.3 s.
  EXPECT_NE(support::read_text(dir / "case3/summary.json").find("\"outcome\": \"escape\""), std::string::npos);
  // The header gives the triple as run, not the case's own V_h of 0.25 m/s.
  EXPECT_NE(r.out.find("case 3 (theta_h = 65 deg, K_h = 7, V_h = 0.1 m/s)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "case3/snapshots.png"));

  const auto unknown = run_dualcap({"case", "3", "--set", "contact.contact.stifness=1"}, dir.path());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown parameter \"contact.contact.stifness\": did you mean contact.contact.stiffness?"),
            std::string::npos)
      << unknown.err;
  const auto far = run_dualcap({"case", "3", "--set", "springiness=1"}, dir.path());
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.err.find("unknown parameter \"springiness\" (known: plant.base.mass,"), std::string::npos) << far.err;
  const auto bad_value = run_dualcap({"case", "1", "--set", "contact.contact.friction=lots"}, dir.path());
  EXPECT_EQ(bad_value.exit_code, 2);
  EXPECT_EQ(bad_value.err, "dualcap case: error: contact.contact.friction: \"lots\" is not a number\n");
  EXPECT_EQ(run_dualcap({"case", "4"}, dir.path()).exit_code, 2);
  EXPECT_EQ(run_dualcap({"case"}, dir.path()).exit_code, 2);
  const auto list = run_dualcap({"case", "--list-parameters"}, dir.path());
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("controller.control.tracking_angle            deg        real     65"), std::string::npos) << list.out;
}

TEST(CaseCommand, WithoutPythonItSaysSoAndKeepsTheData) {
  ScratchDir dir("case");
  const auto r = run_dualcap({"case", "2", "--set", "run.end_time=0.2"}, dir.path(), {{"DUALCAP_PYTHON", "/nonexistent/python3"}});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("figures skipped: no Python interpreter at /nonexistent/python3"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "case2/trajectory.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "case2/summary.json"));
}

TEST(SweepCommand, SweepsAGridShardsItAndMergesTheShards) {
  ScratchDir dir("sweep-cli");
  support::write_text(dir / "small.grid", support::kSmallGrid);
  const auto full = run_dualcap({"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--set", "controller.capture.rule=0", "--set", "plant.init.target.dx=0", "--jobs", "2", "--out", "full"},
                            dir.path());
  ASSERT_EQ(full.exit_code, 0) << full.err;
  EXPECT_NE(full.out.find("sweep: 8 of 8 runs in this invocation (0 failed)"), std::string::npos) << full.out;
  EXPECT_NE(full.err.find("sweep: done, 8 runs"), std::string::npos) << full.err;  // not a TTY: plain lines
  for (const char* shard : {"1/2", "2/2"}) {
    const std::string out = std::string("shard") + shard[0];
    const auto r = run_dualcap({"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--set", "controller.capture.rule=0", "--set", "plant.init.target.dx=0", "--shard", shard, "--out", out,
                            "--progress", "none"},
                           dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.find("ETA") == std::string::npos && r.err.find("sweep: done") == std::string::npos) << r.err;
  }
  const auto merged = run_dualcap({"merge", "merged/sweep.csv", "shard1/sweep.csv", "shard2/sweep.csv"}, dir.path());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(support::without_wall_time(support::read_text(dir / "merged/sweep.csv")),
            support::without_wall_time(support::read_text(dir / "full/sweep.csv")));
  const auto missing = run_dualcap({"merge", "m.csv", "shard1/sweep.csv"}, dir.path());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("4 of 8 runs missing from the shards: 1, 3, 5, 7"), std::string::npos) << missing.err;
  const auto again = run_dualcap({"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--set", "controller.capture.rule=0", "--set", "plant.init.target.dx=0", "--out", "full"}, dir.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists: --resume finishes that sweep"), std::string::npos) << again.err;

  if (!support::python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (python3-matplotlib)";
  for (const char* d : {"full", "merged"}) {
    EXPECT_TRUE(starts_with_bytes(dir / d / "outcome_maps.png", kPng)) << d;
    EXPECT_TRUE(starts_with_bytes(dir / d / "outcome_map_V0.25.png", kPng)) << d;
    const std::string counts = support::read_text(dir / d / "outcome_counts.md");
    EXPECT_NE(counts.find("| 0.25 | 4 | 0 | 0 | 0 | 4 |"), std::string::npos) << counts;
    EXPECT_NE(counts.find("| 0.1 | 0 | 0 | 4 | 0 | 4 |"), std::string::npos) << counts;
  }
}

// A row no sweep writes: merge and --resume refuse it in one line naming the file, the line, the
// run and the field, exit 2, and change no file.
TEST(SweepCommand, MergeAndResumeRefuseABadRowInOneLine) {
  ScratchDir dir("sweep-cli-rows");
  support::write_text(dir / "small.grid", support::kSmallGrid);
  const std::vector<std::string> sweep{"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--progress", "none"};
  for (const char* shard : {"1/2", "2/2"}) {
    std::vector<std::string> words = sweep;
    words.insert(words.end(), {"--shard", shard, "--out", std::string("shard") + shard[0]});
    ASSERT_EQ(run_dualcap(words, dir.path()).exit_code, 0);
  }
  const auto table = dir / "shard1" / "sweep.csv";  // runs 0, 2, 4, 6
  support::write_text(table, support::with_field(support::read_text(table), 2, "outcome", "banana"));
  const auto before = support::snapshot(dir.path());
  const auto merged = run_dualcap({"merge", "merged/sweep.csv", "shard1/sweep.csv", "shard2/sweep.csv"}, dir.path());
  EXPECT_EQ(merged.exit_code, 2);
  EXPECT_EQ(merged.err,
            "dualcap merge: error: shard1/sweep.csv:3: run 2: outcome: \"banana\" is not capture, base_collision or escape "
            "(status ok)\n");
  std::vector<std::string> resume = sweep;
  resume.insert(resume.end(), {"--shard", "1/2", "--out", "shard1", "--resume"});
  const auto resumed = run_dualcap(resume, dir.path());
  EXPECT_EQ(resumed.exit_code, 2);
  EXPECT_EQ(resumed.err,
            "dualcap sweep: error: shard1/sweep.csv:3: run 2: outcome: \"banana\" is not capture, base_collision or escape "
            "(status ok)\n");
  EXPECT_EQ(support::snapshot(dir.path()), before);
}

TEST(SweepCommand, RefusesBadOptions) {
  ScratchDir dir("sweep-cli");
  const auto shard = run_dualcap({"sweep", "--shard", "3/2"}, dir.path());
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("--shard: \"3/2\" is not K/N with 1 <= K <= N"), std::string::npos) << shard.err;
  // The library's typed refusal, in the CLI's words: which flags choose another system.
  const auto no_system = run_dualcap({"sweep", "--engine", "fmu", "--system", "nowhere.ssp"}, dir.path());
  EXPECT_EQ(no_system.exit_code, 2);
  EXPECT_NE(no_system.err.find("--engine fmu: no capture system at nowhere.ssp (build the target capture_ssp, or give --system FILE)"),
            std::string::npos)
      << no_system.err;
  EXPECT_EQ(run_dualcap({"sweep", "--jobs", "0"}, dir.path()).exit_code, 2);
  EXPECT_EQ(run_dualcap({"sweep", "--monte-carlo", "5"}, dir.path()).exit_code, 2);
  EXPECT_EQ(run_dualcap({"sweep", "--engine", "warp"}, dir.path()).exit_code, 2);
  const auto varied = run_dualcap({"sweep", "--set", "controller.control.speed_ratio=3"}, dir.path());
  EXPECT_EQ(varied.exit_code, 2);
  EXPECT_NE(varied.err.find("--set controller.control.speed_ratio: the sweep varies it"), std::string::npos) << varied.err;
  support::write_text(dir / "bad.grid", "controller.control.speed_ratio = 1, 2\nfriction = 0.1\n");
  const auto r = run_dualcap({"sweep", "--grid", "bad.grid"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.grid:2: unknown parameter \"friction\""), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "sweep"));
}

// Probability maps end to end: 2 x 2 cells x 4 draws of the start's uncertainty, resumable,
// with per-cell probabilities that sum to one and the maps drawn.
TEST(SweepCommand, PerCellDrawsGiveProbabilityMaps) {
  ScratchDir dir("sweep-per-cell");
  support::write_text(dir / "cells.grid",
                      "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 1, 7\nV_h = 0.25\n");
  support::write_text(dir / "start.dist",
                      "plant.init.target.dx = uniform -0.001 0.001\nplant.init.target.dy = uniform -0.001 0.001\n"
                      "plant.init.target.omega = uniform 2.85 3.15\n");
  const std::vector<std::string> sweep{"sweep", "--grid", "cells.grid", "--per-cell", "4", "--dist", "start.dist",
                                       "--seed", "3", "--set", "run.end_time=2", "--engine", "direct", "--jobs", "2",
                                       "--progress", "none", "--out", "p"};
  const auto r = run_dualcap(sweep, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("sweep: 16 of 16 runs"), std::string::npos) << r.out;
  EXPECT_TRUE(starts_with_bytes(dir / "p/probability_maps.png", kPng)) << r.out << r.err;
  const auto rows = support::lines_of(support::read_text(dir / "p/probabilities.csv"));
  ASSERT_EQ(rows.size(), 5u);  // header + 4 cells
  EXPECT_EQ(rows[0], "controller.control.tracking_angle,controller.control.speed_ratio,V_h,draws,p_capture,"
                     "p_base_collision,p_escape,failed");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = support::csv_fields(rows[i]);
    ASSERT_EQ(f.size(), 8u);
    EXPECT_EQ(f[3], "4");
    EXPECT_NEAR(std::stod(f[4]) + std::stod(f[5]) + std::stod(f[6]), 1.0, 1e-3) << rows[i];
  }
  // The sweep's design is recorded: --resume continues it, another seed is another sweep.
  std::vector<std::string> resume = sweep;
  resume.emplace_back("--resume");
  const auto again = run_dualcap(resume, dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("16 already done"), std::string::npos) << again.out;
  std::vector<std::string> other = resume;
  other[8] = "4";  // --seed 4
  EXPECT_NE(run_dualcap(other, dir.path()).exit_code, 0);
  // Without --dist, and with --monte-carlo as well: refused.
  EXPECT_EQ(run_dualcap({"sweep", "--per-cell", "4", "--out", "q"}, dir.path()).exit_code, 2);
  EXPECT_EQ(run_dualcap({"sweep", "--per-cell", "4", "--monte-carlo", "3", "--dist", "start.dist", "--out", "q"}, dir.path())
                .exit_code,
            2);
}

TEST(CaseCommand, WritesTrajectoryMatWithTheCsvsColumnsAndTheSummary) {
  if (!dualcap::testing::python_has_scipy()) GTEST_SKIP() << "/usr/bin/python3 has no scipy (python3-scipy)";
  ScratchDir dir("case-mat");
  const auto r = run_dualcap({"case", "2", "--set", "run.end_time=0.2", "--out", "c", "--no-figures"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = support::lines_of(support::read_text(dir / "c/trajectory.csv"));
  const std::string shape = "same " + std::to_string(rows.size() - 1) + " x 57\n";
  EXPECT_EQ(dualcap::testing::run_python(dualcap::testing::kCompareMatWithCsv, {dir / "c/trajectory.mat", dir / "c/trajectory.csv"}),
            shape);
  const std::string summary = support::read_text(dir / "c/summary.json");
  const auto fields = dualcap::testing::run_python(R"(
import sys, scipy.io
s = scipy.io.loadmat(sys.argv[1])['summary'][0, 0]
print(str(s['outcome'][0]), repr(float(s['end_time'][0, 0])), int(s['impacts1'][0, 0]))
)", {dir / "c/trajectory.mat"});
  EXPECT_EQ(fields.substr(0, fields.find(' ')), json_field(summary, "outcome").substr(1, json_field(summary, "outcome").size() - 2))
      << fields;
}

TEST(SweepCommand, WritesSweepMatWithTheTablesColumns) {
  if (!dualcap::testing::python_has_scipy()) GTEST_SKIP() << "/usr/bin/python3 has no scipy (python3-scipy)";
  ScratchDir dir("sweep-mat");
  support::write_text(dir / "small.grid", support::kSmallGrid);
  const auto r = run_dualcap({"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--set", "controller.capture.rule=0",
                              "--set", "plant.init.target.dx=0", "--out", "s", "--progress", "none", "--no-figures"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto header = support::lines_of(support::read_text(dir / "s/sweep.csv"))[0];
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_EQ(dualcap::testing::run_python(dualcap::testing::kCompareMatWithCsv, {dir / "s/sweep.mat", dir / "s/sweep.csv"}),
            "same 8 x " + std::to_string(columns) + "\n");
}
