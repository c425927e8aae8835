// Every row merge and --resume read is checked (dualcap/sweep/row_check.hpp): one row of each
// bad class is refused with the file, the line, the run and the field, in one line, and the
// refusal leaves every file as it was. Designs read back from sweep.json for merge's check.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcap/sweep/design_text.hpp"
#include "dualcap/sweep/merge.hpp"
#include "dualcap/sweep/monte_carlo.hpp"
#include "dualcap/sweep/row_check.hpp"
#include "support.hpp"

using namespace dualcap::sweep;
using support::ScratchDir;
namespace fs = std::filesystem;

namespace {

// One sweep of the small grid, whole and in 3 shards, made once and copied by each test.
class BadRows : public ::testing::TestWithParam<support::BadRow> {
 protected:
  static void SetUpTestSuite() {
    pristine_ = std::make_unique<ScratchDir>("rows-pristine");
    (void)run_sweep(support::small_sweep(*pristine_ / "full", 2));
    for (std::size_t k = 1; k <= 3; ++k) {
      SweepSettings s = support::small_sweep(*pristine_ / ("shard" + std::to_string(k)), 1);
      s.shard = Shard{k, 3};
      (void)run_sweep(s);
    }
  }
  static void TearDownTestSuite() { pristine_.reset(); }
  void SetUp() override { fs::copy(pristine_->path(), dir_.path(), fs::copy_options::recursive); }

  // Applies the parameter's edit to `table`.
  void spoil(const fs::path& table) const { support::write_text(table, GetParam().edit(support::read_text(table))); }
  // The refusal's text, checked to be one line naming `file`; "(accepted)" if there was none.
  template <typename Read>
  std::string refusal(Read read, const fs::path& file) const {
    try {
      read();
    } catch (const RowError& e) {
      const std::string text = e.what();
      EXPECT_EQ(text.find('\n'), std::string::npos) << text;
      EXPECT_EQ(text.rfind(file.string() + ":", 0), 0u) << text;
      return text;
    }
    return "(accepted)";
  }

  static inline std::unique_ptr<ScratchDir> pristine_;
  ScratchDir dir_{"rows"};
};

std::string param_name(const ::testing::TestParamInfo<support::BadRow>& info) { return info.param.name; }

}  // namespace

TEST_P(BadRows, MergeRefusesTheShard) {
  const std::vector<fs::path> shards{dir_ / "shard1" / "sweep.csv", dir_ / "shard2" / "sweep.csv", dir_ / "shard3" / "sweep.csv"};
  const fs::path& bad = shards[GetParam().run % 3];
  spoil(bad);
  const auto before = support::snapshot(dir_.path());
  const std::string message = refusal([&] { (void)merge_tables(dir_ / "merged" / "sweep.csv", shards); }, bad);
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
  EXPECT_EQ(support::snapshot(dir_.path()), before);
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_P(BadRows, ResumeRefusesTheTable) {
  const fs::path table = dir_ / "full" / "sweep.csv";
  const std::string full = support::read_text(table);
  spoil(table);
  SweepSettings again = support::small_sweep(dir_ / "full", 1);
  again.resume = true;
  if (GetParam().resume_reruns) {  // --resume's own repair: the cut run is run again
    const SweepReport r = run_sweep(again);
    EXPECT_EQ(r.ran, 1u);
    EXPECT_EQ(support::without_wall_time(support::read_text(table)), support::without_wall_time(full));
    return;
  }
  const auto before = support::snapshot(dir_.path());
  const std::string message = refusal([&] { (void)run_sweep(again); }, table);
  EXPECT_NE(message.find(GetParam().message), std::string::npos) << message;
  EXPECT_EQ(support::snapshot(dir_.path()), before);
}

INSTANTIATE_TEST_SUITE_P(EachClass, BadRows, ::testing::ValuesIn(support::bad_rows()), param_name);

TEST(RowCheck, AGoodTableAndItsLineNumbers) {
  ScratchDir dir("rows-good");
  const SweepReport r = run_sweep(support::small_sweep(dir / "out", 2));
  const SweepTable table = read_sweep_table(r.table);
  const GridDesign design(parse_grid(support::kSmallGrid, "grid"));
  EXPECT_NO_THROW(check_rows(table, r.table, {.design = &design}));
  EXPECT_NO_THROW(check_rows(table, r.table));
  // A failed run's row (a refused stiffness) passes: no result, the error in words.
  const std::string grid = std::string(support::kSmallGrid) + "contact.contact.stiffness = -1\n";
  const SweepReport failed = run_sweep(support::small_sweep(dir / "failed", 2, grid));
  const GridDesign failed_design(parse_grid(grid, "grid"));
  EXPECT_NO_THROW(check_rows(read_sweep_table(failed.table), failed.table, {.design = &failed_design}));
  // A table of another design: its header.
  const GridDesign other(parse_grid("V_h = 0.1, 0.25\n", "grid"));
  try {
    check_rows(table, r.table, {.design = &other});
    ADD_FAILURE() << "accepted another design's table";
  } catch (const RowError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.field(), "header");
  }
}

TEST(RowCheck, MergeWithoutManifestsStillChecksTheResults) {
  ScratchDir dir("rows-no-manifest");
  std::vector<fs::path> shards;
  for (std::size_t k = 1; k <= 2; ++k) {
    SweepSettings s = support::small_sweep(dir / ("shard" + std::to_string(k)), 1);
    s.shard = Shard{k, 2};
    shards.push_back(run_sweep(s).table);
    fs::remove(dir / ("shard" + std::to_string(k)) / "sweep.json");
  }
  // Without sweep.json the design is unknown: a changed K_h cannot be told, and the note says so.
  support::write_text(shards[0], support::with_field(support::read_text(shards[0]), 2, "controller.control.speed_ratio", "9"));
  const MergeReport merged = merge_tables(dir / "m" / "sweep.csv", shards);
  ASSERT_EQ(merged.notes.size(), 2u);
  EXPECT_NE(merged.notes[1].find("not against the design"), std::string::npos) << merged.notes[1];
  support::write_text(shards[0], support::with_field(support::read_text(shards[0]), 2, "final_base_omega", "-nan"));
  EXPECT_THROW((void)merge_tables(dir / "n" / "sweep.csv", shards), RowError);
  EXPECT_FALSE(fs::exists(dir / "n"));
}

TEST(DesignText, EveryKindOfDesignReadsBackFromItsDescription) {
  const GridDesign grid(parse_grid(support::kSmallGrid, "grid"));
  const auto distributions = parse_distributions("plant.target.inertia = uniform 0.003 0.004\ncontact.contact.friction = normal 0.1 0.02\n", "d");
  const MonteCarloDesign monte_carlo(distributions, 6, 11);
  const PerCellDesign per_cell(grid, distributions, 3, 5);
  for (const Design* design : std::initializer_list<const Design*>{&grid, &monte_carlo, &per_cell}) {
    const auto back = design_from_description(design->description());
    ASSERT_EQ(back->size(), design->size()) << design->description();
    std::vector<double> a(design->parameters().size()), b(a.size());
    for (std::size_t id = 0; id < design->size(); ++id) {
      design->values(id, a);
      back->values(id, b);
      EXPECT_EQ(a, b) << design->description() << " run " << id;
    }
  }
  EXPECT_THROW((void)design_from_description("grid; no.such.parameter = 1"), std::invalid_argument);
  EXPECT_THROW((void)design_from_description("latin-hypercube; runs = 4"), std::invalid_argument);
  EXPECT_THROW((void)design_from_description("monte-carlo; runs = 4"), std::invalid_argument);
}
