#include "dualcap/reproduction/report.hpp"

#include <array>
#include <map>

#include "format.hpp"

namespace dualcap::reproduction {
namespace {

// Markdown table cells may not hold '|' or line breaks.
std::string cell(std::string text) {
  for (char& ch : text) {
    if (ch == '|') ch = '/';
    if (ch == '\n') ch = ' ';
  }
  return text;
}

std::string settings_text(const Variant& v) {
  if (v.assignments.empty()) return "the defaults (Table 1, Table 2, docs/MODEL.md)";
  std::string text;
  for (const std::string& a : v.assignments) text += (text.empty() ? "`" : ", `") + a + "`";
  return text;
}

std::string outcome_counts(const Tally& t) {
  std::string text = format("%d / %d / %d", t.capture, t.base_collision, t.escape);
  if (t.failed > 0) text += format(" (+%d failed)", t.failed);
  return text;
}

const VariantResult* find(const std::vector<VariantResult>& results, const std::string& name) {
  for (const VariantResult& r : results) {
    if (r.variant.name == name) return &r;
  }
  return nullptr;
}

// Runs of `r` with the outcome its reference gives at the same grid point.
std::string same_as_reference(const VariantResult& r, const std::vector<VariantResult>& results) {
  const VariantResult* reference = find(results, r.variant.reference);
  if (reference == nullptr) return "–";
  int same = 0;
  for (const RunResult& run : r.results.runs) {
    const auto other = reference->results.at(run.tracking_angle_deg, run.speed_ratio, run.approach_speed);
    same += other && !other->failed && !run.failed && other->outcome == run.outcome ? 1 : 0;
  }
  return format("%d of %zu (`%s`)", same, r.results.runs.size(), reference->variant.name.c_str());
}

void summary_table(std::string& out, const std::vector<VariantResult>& results) {
  const std::vector<Finding>& keys = results.front().findings;
  out += "| sweep | green / red / orange | at first contact | same outcome as |";
  for (const Finding& f : keys) out += " " + f.key + " |";
  out += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < keys.size(); ++i) out += "---|";
  out += "\n";
  for (const VariantResult& r : results) {
    out += "| `" + r.variant.name + "` | " + outcome_counts(r.tallies.total) + " | " +
           std::to_string(r.tallies.total.first_contact_captures) + " | " + same_as_reference(r, results) + " |";
    for (const Finding& f : r.findings) out += std::string(" ") + symbol(f.verdict) + " |";
    out += "\n";
  }
}

void findings_table(std::string& out, const std::vector<Finding>& findings) {
  out += "| statement of the paper | ours | verdict |\n|---|---|---|\n";
  for (const Finding& f : findings) {
    out += "| " + cell(f.paper) + " | " + cell(f.ours) + " | " + symbol(f.verdict) + " " + to_string(f.verdict) + " |\n";
  }
}

void counts_table(std::string& out, const char* axis, const char* value_format, const std::map<double, Tally>& tallies) {
  out += format("| %s | capture | base collision | escape (of which by the end time) | failed | captured at first contact |\n",
                axis);
  out += "|---|---|---|---|---|---|\n";
  for (const auto& [value, t] : tallies) {
    out += "| " + format(value_format, value) +
           format(" | %d | %d | %d (%d) | %d | %d |\n", t.capture, t.base_collision, t.escape, t.escapes_by_end_time,
                  t.failed, t.first_contact_captures);
  }
}

void variant_section(std::string& out, const VariantResult& r, const char* heading) {
  out += format("%s `%s`: %s\n\n", heading, r.variant.name.c_str(), r.variant.cause.c_str());
  out += "Settings: " + settings_text(r.variant) + ". Runs: " + std::to_string(r.tallies.total.runs());
  if (r.wall_seconds > 0.0) out += format(" in %.1f s", r.wall_seconds);
  out += ". Results: `" + r.variant.name + "/sweep.csv`, maps `" + r.variant.name + "/outcome_maps.png`";
  if (r.variant.with_cases) {
    out += "; Cases 1-3 in `" + r.variant.name + "/case1/` … `case3/` (trajectory, summary, snapshots, angular "
           "velocities, animation)";
  }
  out += ".\n\n";
  findings_table(out, r.findings);
  out += "\n";
  counts_table(out, "V_h (m/s)", "%g", r.tallies.by_approach_speed);
  out += "\n";
  counts_table(out, "θ_h (deg)", "%g", r.tallies.by_tracking_angle);
  out += "\n";
}

// One count of a variant for the discussion, or "(not run)".
std::string count_of(const std::vector<VariantResult>& results, const std::string& name, int Tally::*field) {
  const VariantResult* r = find(results, name);
  return r == nullptr ? std::string("(not run)") : std::to_string(r->tallies.total.*field) + " in `" + name + "`";
}

// The default reading is argued once, in docs/MODEL.md; the report links to it.
void default_reading(std::string& out) {
  out += "## The default reading\n\n";
  out +=
      "The default reading is argued once, in docs/MODEL.md (§2 the start, §4 the capture sequence, §5.4 the "
      "grasp), from the paper and the physics before any score; Tables 1 and 2 stay as printed and no parameter was "
      "tuned to a statement. The variant `earlier` sets each of its choices back; `only_X` adds one choice to "
      "`earlier`, `without_X` removes one from the default (the ablation below).\n\n";
}

// The ablation: each choice alone on the earlier reading and removed from the default.
void ablation(std::string& out, const std::vector<VariantResult>& results) {
  const VariantResult* earlier = find(results, "earlier");
  if (earlier == nullptr) return;
  const VariantResult& base = results.front();
  const auto statements_held = [](const VariantResult& r) {
    int held = 0;
    for (const Finding& f : r.findings) held += f.verdict == Verdict::reproduced;
    return held;
  };
  out += "## Ablation: each choice alone and removed\n\n";
  out += "| choice | alone on `earlier`: green / red / orange | statements held | removed from the default: green / "
         "red / orange | statements held |\n|---|---|---|---|---|\n";
  out += "| none (`earlier`) / all (`" + base.variant.name + "`) | " + outcome_counts(earlier->tallies.total) + " | " +
         std::to_string(statements_held(*earlier)) + " | " + outcome_counts(base.tallies.total) + " | " +
         std::to_string(statements_held(base)) + " |\n";
  for (const std::string& choice : ablation_choices()) {
    const VariantResult* alone = find(results, "only_" + choice);
    const VariantResult* without = find(results, "without_" + choice);
    out += "| " + choice + " | ";
    out += alone ? outcome_counts(alone->tallies.total) + " | " + std::to_string(statements_held(*alone)) : "– | –";
    out += " | ";
    out += without ? outcome_counts(without->tallies.total) + " | " + std::to_string(statements_held(*without)) : "– | –";
    out += " |\n";
  }
  out += "\n";
}

// What the comparison shows about our model, with the numbers of these sweeps.
void discussion(std::string& out, const std::vector<VariantResult>& results) {
  const VariantResult& base = results.front();
  const Tally& t = base.tallies.total;
  out += "## What the readings show\n\n";
  out += format(
      "1. **How the default's runs end.** In `%s`: %d captures (%d at the first contact), %d base collisions, %d "
      "escapes: %d by the end time, %d with an arm singular, %d with the tracking arm unable to reach its confluence "
      "point, %d with the target out of reach (%.2f m from the base).\n",
      base.variant.name.c_str(), t.capture, t.first_contact_captures, t.base_collision, t.escape,
      t.escapes_by_end_time, t.escapes_singular, t.escapes_cannot_reach, t.escapes_out_of_reach,
      scenario::OutcomeRules{}.reach_limit);
  out += format(
      "2. **The start.** Captures with the target 10 mm towards hand 1 / 5 mm / 20 mm towards hand 2: %s / %s / %s; "
      "centred (both hands touch at once): %s; base collisions with the target also 5 mm towards the base: %s.\n",
      count_of(results, "target_dx_m10mm", &Tally::capture).c_str(),
      count_of(results, "target_dx_p5mm", &Tally::capture).c_str(),
      count_of(results, "target_dx_p20mm", &Tally::capture).c_str(),
      count_of(results, "without_one_hand_first", &Tally::capture).c_str(),
      count_of(results, "target_dy_m5mm", &Tally::base_collision).c_str());
  out += format(
      "3. **Variants from evidence.** Captures with tips of 0.02 m: %s; with the target's inertia 0.03583 / 0.01775 "
      "kg m2: %s / %s.\n",
      count_of(results, "tip_d20mm", &Tally::capture).c_str(), count_of(results, "ring_inertia", &Tally::capture).c_str(),
      count_of(results, "disc_inertia", &Tally::capture).c_str());
  out +=
      "4. **Repeated impacts are sensitive.** A cell's outcome can change with a millimetre of the start: the "
      "probability maps below give each cell's outcomes under the start's uncertainty.\n";
  out += "5. **What the default does not reproduce, and which readings do.**\n";
  for (std::size_t i = 0; i < base.findings.size(); ++i) {
    const Finding& f = base.findings[i];
    if (f.verdict == Verdict::reproduced || f.verdict == Verdict::not_evaluated) continue;
    std::string by;
    for (std::size_t k = 1; k < results.size(); ++k) {
      if (i < results[k].findings.size() && results[k].findings[i].verdict == Verdict::reproduced) {
        by += (by.empty() ? "`" : ", `") + results[k].variant.name + "`";
      }
    }
    out += "   - " + f.key + " (" + to_string(f.verdict) + "): " + f.ours + "; reproduced by " +
           (by.empty() ? std::string("no reading run") : by) + ".\n";
  }
  out += "\n";
}

// How robust each statement is under the start's uncertainty: draw k of every cell (run ids
// cell * per_cell + k) is one grid of the paper with its own start per cell, and each statement
// is judged on each such grid.
void robustness_table(std::string& out, const ProbabilityMaps& p) {
  if (p.per_cell == 0) return;
  std::vector<SweepResults> draws(p.per_cell);
  for (const RunResult& r : p.results.runs) draws[r.run_id % p.per_cell].runs.push_back(r);
  std::vector<std::array<int, 3>> verdicts;  // reproduced, partly, not reproduced per statement
  std::vector<Finding> keys;
  for (const SweepResults& d : draws) {
    const std::vector<Finding> findings = evaluate_statements(d);
    if (keys.empty()) {
      keys = findings;
      verdicts.assign(findings.size(), {0, 0, 0});
    }
    for (std::size_t i = 0; i < findings.size() && i < verdicts.size(); ++i) {
      const Verdict v = findings[i].verdict;
      verdicts[i][v == Verdict::reproduced ? 0 : v == Verdict::partly ? 1 : 2] += v != Verdict::not_evaluated;
    }
  }
  out += format("How robust each statement is: draw k of every cell is one grid with its own start per cell; of the "
                "%zu such grids, the statement is judged on each.\n\n",
                p.per_cell);
  out += "| statement | ✓ reproduced | ~ partly | ✗ not reproduced |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out += format("| %s | %d | %d | %d |\n", keys[i].key.c_str(), verdicts[i][0], verdicts[i][1], verdicts[i][2]);
  }
  out += "\n";
}

// Each cell's outcomes as probabilities, summarised per V_h; the maps are the figure.
void probability_section(std::string& out, const ProbabilityMaps& p) {
  struct Cell {
    int runs = 0, capture = 0, base = 0, escape = 0;
  };
  std::map<std::array<double, 3>, Cell> cells;
  for (const RunResult& r : p.results.runs) {
    Cell& c = cells[{r.approach_speed, r.tracking_angle_deg, r.speed_ratio}];
    ++c.runs;
    if (r.failed) continue;
    c.capture += r.outcome == scenario::Outcome::capture;
    c.base += r.outcome == scenario::Outcome::base_collision;
    c.escape += r.outcome == scenario::Outcome::escape;
  }
  out += "## Probability maps (the default reading)\n\n";
  const std::string took = p.wall_seconds > 0.0 ? format(", %.0f s", p.wall_seconds) : std::string();
  out += format("Each cell of the grid run %zu times with the start drawn from %s (`%s/sweep.csv`, %zu runs%s). "
                "Per-cell probabilities: `%s/probabilities.csv`; maps with a colour scale: `%s/probability_maps.png`.\n\n",
                p.per_cell, p.draws.c_str(), p.directory.c_str(), p.results.runs.size(), took.c_str(),
                p.directory.c_str(), p.directory.c_str());
  out += "| V_h (m/s) | cells | mean P(capture) | mean P(base) | mean P(escape) | cells with P(capture) = 1 | cells with "
         "0 < P(capture) < 1 | cells whose draws disagree |\n|---|---|---|---|---|---|---|---|\n";
  std::map<double, std::array<double, 7>> by_speed;  // cells, sums of P, certain, uncertain, mixed
  for (const auto& [key, c] : cells) {
    auto& row = by_speed[key[0]];
    const double n = c.runs;
    row[0] += 1;
    row[1] += c.capture / n;
    row[2] += c.base / n;
    row[3] += c.escape / n;
    row[4] += c.capture == c.runs;
    row[5] += c.capture > 0 && c.capture < c.runs;
    row[6] += c.capture != c.runs && c.base != c.runs && c.escape != c.runs;
  }
  for (const auto& [speed, row] : by_speed) {
    out += format("| %g | %.0f | %.3f | %.3f | %.3f | %.0f | %.0f | %.0f |\n", speed, row[0], row[1] / row[0],
                  row[2] / row[0], row[3] / row[0], row[4], row[5], row[6]);
  }
  out += "\n";
  robustness_table(out, p);
}

}  // namespace

VariantResult evaluate(Variant variant, SweepResults results, double wall_seconds) {
  VariantResult r{std::move(variant), std::move(results), {}, {}, wall_seconds};
  r.findings = evaluate_statements(r.results);
  r.tallies = tally(r.results);
  return r;
}

std::string reproduction_report(const ReportContext& context, const std::vector<VariantResult>& results) {
  std::string out = "# Reproduction of the paper's results\n\n";
  out += "Generated by `dualcap reproduce` (" + context.generated + ", engine `" + context.engine + "`" +
         (context.jobs > 0 ? format(", %u jobs", context.jobs) : std::string()) + ") over " + context.grid +
         ". Paths are relative to the output directory. Outcome rules: README \"Outcome rules\" (docs/MODEL.md §5): green capture, red base collision, orange "
         "escape (an arm singular or unable to reach its confluence point, the target out of reach, or nothing decided by the end time). Verdicts: ✓ "
         "reproduced, ~ partly, ✗ not reproduced, – not evaluated; the rule behind each verdict is written beside "
         "its statement in `master/capture/reproduction/src/statements.cpp`.\n\n";
  if (results.empty()) return out + "No sweep was run.\n";
  default_reading(out);
  out += "## The score: every reading against the paper's statements\n\n";
  summary_table(out, results);
  out += "\n";
  ablation(out, results);
  discussion(out, results);
  if (context.probability) probability_section(out, *context.probability);
  out += "## The default reading's results\n\n";
  variant_section(out, results.front(), "###");
  if (results.size() > 1) {
    out += "## Variants: the plausible causes\n\n";
    for (std::size_t i = 1; i < results.size(); ++i) variant_section(out, results[i], "###");
  }
  return out;
}

}  // namespace dualcap::reproduction
