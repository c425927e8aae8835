#include "dualcap/reproduction/report.hpp"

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

// What the comparison shows about our model, with the numbers of these sweeps.
void discussion(std::string& out, const std::vector<VariantResult>& results) {
  const VariantResult& base = results.front();
  const Tally& t = base.tallies.total;
  out += "## What differs from the paper, and what the variants test\n\n";
  out += format(
      "1. **The symmetric start.** With Table 2 as printed the robot is mirror-symmetric and the target sits midway "
      "between the hands, so both hands reach it in the same communication step, and docs/MODEL.md §5's rule (both "
      "hands in contact in one step) declares a capture at the first contact: %d of the %d captures of `%s`. The "
      "paper's alternating impacts need a one-sided first contact, and its text does not say what made it "
      "one-sided. We keep Table 2 as the default (no default is tuned) and test candidates. Table 1's literal "
      "arm-2 link 3 puts hand 2 only 0.8 mm further away, so it arrives milliseconds after hand 1 (captures at "
      "the first contact: %s). Offsets of the target along x make the first contact one-sided (captures at the "
      "first contact: %s, %s, %s) and give repeated, alternating impacts; the trends of the paper that these "
      "sweeps then show are in the summary table.\n",
      t.first_contact_captures, t.capture, base.variant.name.c_str(),
      count_of(results, "link3_literal", &Tally::first_contact_captures).c_str(),
      count_of(results, "target_dx_p2mm", &Tally::first_contact_captures).c_str(),
      count_of(results, "target_dx_p5mm", &Tally::first_contact_captures).c_str(),
      count_of(results, "target_dx_p10mm", &Tally::first_contact_captures).c_str());
  out += format(
      "2. **Base collisions.** Sec. 6.1.2 explains the red cells by a hand hitting above the target's centre, "
      "which pushes the target towards the base. With the target on the hands' line no hit is above its centre "
      "and base collisions are rare (%s); starting it 10 mm towards the base (`target_dy_m10mm`) gives %s, and "
      "the base-collision trends in the summary table.\n",
      count_of(results, "target_dx_p10mm", &Tally::base_collision).c_str(),
      count_of(results, "target_dy_m10mm", &Tally::base_collision).c_str());
  out += format(
      "3. **A target brought to rest.** Eq. (19) scales the tracking hand's speed with |v_t|, and with "
      "|Q - p_h| / |Q - x_p|: when an impact leaves the target nearly at rest the tracking hand slows as it closes "
      "in and nothing is decided until the end time (escapes by the end time: %s). Letting the hand head for a "
      "target slower than 5 mm/s at 0.05 m/s (`rest_speed`) leaves %s. Aiming the hand to arrive touching "
      "(`confluence_offset_rs`) makes this the rule: %s, the tracking hand approaching a nearly resting target "
      "without reaching it.\n",
      count_of(results, "target_dx_p10mm", &Tally::escapes_by_end_time).c_str(),
      count_of(results, "rest_speed", &Tally::escapes_by_end_time).c_str(),
      count_of(results, "confluence_offset_rs", &Tally::escapes_by_end_time).c_str());
  out +=
      "4. **Modelling choices of docs/MODEL.md** — the clamped normal force (`unclamped_normal`), link 3's centre of "
      "mass (`link3_com_tip`), the table's target inertia (`disc_inertia`) — and the communication step "
      "(`step_0.5ms`) are each varied on the +10 mm start; the column \"same outcome as\" counts the runs whose "
      "outcome they leave unchanged. The target's inertia changes only its spin: with Coulomb friction whose slip "
      "keeps its direction, the contact forces do not depend on it.\n";
  int out_of_reach = 0, runs = 0;
  for (const VariantResult& r : results) {
    out_of_reach += r.tallies.total.escapes_out_of_reach;
    runs += r.tallies.total.runs();
  }
  out += format(
      "5. **The tracking angle.** The paper finds the most captures at theta_h = 65° and fewer above it, because "
      "with rarer impacts the target leaves the arms' working range (Sec. 6.2). The per-theta_h tables below give "
      "our counts. In all %zu sweeps together the target left the reach (%.2f m from the base) in %d of %d runs%s\n\n",
      results.size(), scenario::OutcomeRules{}.reach_limit, out_of_reach, runs,
      20 * out_of_reach < runs ? ": the mechanism of the paper's decline above 65° hardly acts in our model." : ".");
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
         "escape (an arm singular, the target out of reach, or nothing decided by the end time). Verdicts: ✓ "
         "reproduced, ~ partly, ✗ not reproduced, – not evaluated; the rule behind each verdict is written beside "
         "its statement in `master/reproduction/src/statements.cpp`.\n\n";
  if (results.empty()) return out + "No sweep was run.\n";
  out += "## Summary\n\n";
  summary_table(out, results);
  out += "\n";
  discussion(out, results);
  out += "## Table 2 as printed\n\n";
  variant_section(out, results.front(), "###");
  if (results.size() > 1) {
    out += "## Variants: the plausible causes\n\n";
    for (std::size_t i = 1; i < results.size(); ++i) variant_section(out, results[i], "###");
  }
  return out;
}

}  // namespace dualcap::reproduction
