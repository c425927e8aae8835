// dualcap merge OUT.csv SHARD.csv...: the shards of one sweep (--shard K/N on several machines)
// combined into the table the sweep gives on one machine, checked for duplicate and missing ids.
#include <array>
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "dualcap/sweep/figures.hpp"
#include "dualcap/sweep/merge.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kMergeFlags{
    Flag{"--expect", "N", Arity::One, "the sweep's number of runs (default: total_runs of the shards' sweep.json)"},
    Flag{"--no-figures", "", Arity::Switch, "do not draw the outcome maps"},
};

constexpr CommandSyntax kMergeSyntax{
    "merge", "OUT.csv SHARD.csv...", 2, 100000,
    "Combines the sweep.csv of each shard into OUT.csv sorted by run id, refusing duplicate or\n"
    "missing run ids and shards of different sweeps; writes sweep.json beside OUT.csv and the\n"
    "outcome maps for a sweep over theta_h x K_h x V_h.",
    kMergeFlags};

}  // namespace

int merge_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kMergeSyntax, words);
  if (args.help()) {
    std::fputs(help_text(kMergeSyntax).c_str(), stdout);
    return 0;
  }
  std::optional<std::size_t> expected;
  if (const auto text = args.value("--expect")) {
    std::size_t n = 0;
    const auto [ptr, error] = std::from_chars(text->data(), text->data() + text->size(), n);
    if (text->empty() || error != std::errc() || ptr != text->data() + text->size()) {
      throw UsageError("--expect: \"" + *text + "\" is not a whole number");
    }
    expected = n;
  }
  const std::filesystem::path out = args.operands().front();
  const std::vector<std::filesystem::path> shards(args.operands().begin() + 1, args.operands().end());
  const sweep::MergeReport report = sweep::merge_tables(out, shards, expected);
  std::printf("merge: %zu runs from %zu shards into %s\n", report.rows, shards.size(), out.c_str());
  for (const std::string& note : report.notes) std::printf("  note: %s\n", note.c_str());
  std::fflush(stdout);
  if (args.has("--no-figures")) return 0;
  // Beside OUT, wherever the command runs.
  const std::filesystem::path dir = std::filesystem::absolute(out).parent_path();
  const std::array<std::string, 3> figure_args{out.string(), "--out", dir.string()};
  const auto figures = sweep::run_figure_script("outcome_maps.py", figure_args);
  if (!figures.made()) std::fprintf(stderr, "dualcap merge: %s\n", figures.message.c_str());
  return figures.status == sweep::FigureRun::Status::failed ? 1 : 0;
}

}  // namespace dualcap::cli
