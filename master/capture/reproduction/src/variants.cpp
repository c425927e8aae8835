#include "dualcap/reproduction/variants.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace dualcap::reproduction {
namespace {

// The earlier reading of each choice of the capture sequence (docs/MODEL.md §4, §5.4), one
// setting each, so that the ablation can add or remove one at a time.
const std::vector<std::string> kEarlierHold{"controller.control.hold_stiffness=0"};
const std::vector<std::string> kEarlierImpactEnd{"controller.capture.longest_impact=0", "controller.capture.release_time=0"};
const std::vector<std::string> kEarlierRest{"controller.control.rest_at_approach_speed=0", "controller.control.rest_velocity=1e-9"};
const std::vector<std::string> kEarlierGrasp{"controller.capture.grasp_frame=0"};
const std::vector<std::string> kEarlierSense{"controller.control.tracking_sense=0"};
const std::vector<std::string> kCentredStart{"plant.init.target.dx=0"};

struct Choice {
  const char* name;  // suffix of the variant names
  const char* what;  // the choice in words
  const std::vector<std::string>* earlier;
};
const Choice kChoices[] = {
    {"hold", "held arms that hold (joint stiffness about a still-hand reference)", &kEarlierHold},
    {"impact_end", "an impact that ends (longest impact 0.25 s, release 10 ms)", &kEarlierImpactEnd},
    {"rest_approach", "a target at rest approached at V_h", &kEarlierRest},
    {"robot_grasp", "the grasp closing in relative to the robot", &kEarlierGrasp},
    {"mirror", "theta_h's sense chosen by the first confluence point (mirror-symmetric)", &kEarlierSense},
    {"one_hand_first", "the target 10 mm towards hand 2 (one hand first)", &kCentredStart},
};

std::vector<std::string> joined(std::initializer_list<const std::vector<std::string>*> parts) {
  std::vector<std::string> all;
  for (const auto* part : parts) all.insert(all.end(), part->begin(), part->end());
  return all;
}

std::vector<Variant> make_variants() {
  std::vector<Variant> v{
      {"table2", "the default reading (docs/MODEL.md §4, §5.4): Tables 1 and 2 as printed, the start 10 mm off-centre",
       {}, true, ""},
      {"earlier", "every choice of the capture sequence as in the earlier reading (the ablation's starting point)",
       joined({&kEarlierHold, &kEarlierImpactEnd, &kEarlierRest, &kEarlierGrasp, &kEarlierSense, &kCentredStart}),
       true, "table2"},
  };
  // The ablation: each choice alone on the earlier reading, then each removed from the default.
  for (const Choice& c : kChoices) {
    std::vector<std::string> others;
    for (const Choice& o : kChoices) {
      if (&o != &c) others.insert(others.end(), o.earlier->begin(), o.earlier->end());
    }
    v.push_back({std::string("only_") + c.name, std::string("the earlier reading plus ") + c.what, others, false,
                 "earlier"});
  }
  for (const Choice& c : kChoices) {
    v.push_back({std::string("without_") + c.name, std::string("the default without ") + c.what, *c.earlier, false,
                 "table2"});
  }
  const std::vector<Variant> more{
      {"one_step_rule", "capture when both hands touch in one communication step (controller.capture.rule = 0)",
       {"controller.capture.rule=0"}, false, "table2"},
      {"target_dx_m10mm", "the start's sign: the target 10 mm towards hand 1, which then hits first",
       {"plant.init.target.dx=-0.01"}, false, "table2"},
      {"target_dx_p5mm", "the start's size: 5 mm towards hand 2 (at 0.3 m/s both hands touch)",
       {"plant.init.target.dx=0.005"}, false, "table2"},
      {"target_dx_p20mm", "the start's size: 20 mm towards hand 2", {"plant.init.target.dx=0.02"}, false, "table2"},
      {"target_dy_m5mm", "5 mm towards the base as well: the hands hit above the target's centre (Sec. 6.1.2)",
       {"plant.init.target.dy=-0.005"}, false, "table2"},
      {"tip_d20mm", "hand tips of 0.02 m diameter (the lab's public simulations use 0.02-0.03 m; docs/MODEL.md §1.7)",
       {"plant.tip.radius=0.01"}, false, "table2"},
      {"ring_inertia", "the target's inertia 0.03583 kg m2, a thin ring's order (docs/MODEL.md §1.5)",
       {"plant.target.inertia=0.03583"}, false, "table2"},
      {"disc_inertia", "the target's inertia of a uniform disc (0.01775 kg m2, docs/MODEL.md §1.5)",
       {"plant.target.inertia=0.01775"}, false, "table2"},
      {"link3_literal", "Table 1's arm-2 link 3 as printed (0.06109 m, docs/MODEL.md §1.4)",
       {"plant.arm2.link3.length=0.06109"}, false, "table2"},
      {"link3_com_tip", "link 3's centre of mass at the tip-sphere centre (docs/MODEL.md §1.6)",
       {"both_arms.link3.com_ratio=1"}, false, "table2"},
      {"unclamped_normal", "Eq. (3) unclamped: the damper may pull while the bodies separate (docs/MODEL.md §3)",
       {"contact.contact.normal_law=1"}, false, "table2"},
      {"confluence_offset_rs", "the confluence point moved out by r_s: the hand arrives touching (docs/MODEL.md §4)",
       {"controller.control.confluence_offset=0.1"}, false, "table2"},
  };
  v.insert(v.end(), more.begin(), more.end());
  return v;
}

}  // namespace

const std::vector<std::string>& ablation_choices() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const Choice& c : kChoices) all.emplace_back(c.name);
    return all;
  }();
  return names;
}

const std::vector<Variant>& paper_variants() {
  static const std::vector<Variant> variants = make_variants();  // immutable once built
  return variants;
}

std::vector<Variant> select_variants(std::string_view names) {
  const std::vector<Variant>& all = paper_variants();
  if (names == "all") return all;
  std::vector<Variant> chosen{all.front()};
  if (names == "baseline") return chosen;
  const auto named = [&](std::string_view name) {
    return std::find_if(all.begin(), all.end(), [&](const Variant& v) { return v.name == name; });
  };
  // A variant comes after the one it is compared with, which is added if not chosen.
  const auto add = [&](const Variant& v, auto& self) -> void {
    if (std::any_of(chosen.begin(), chosen.end(), [&](const Variant& c) { return c.name == v.name; })) return;
    if (!v.reference.empty()) self(*named(v.reference), self);
    chosen.push_back(v);
  };
  std::size_t begin = 0;
  while (begin <= names.size()) {
    const std::size_t end = std::min(names.find(',', begin), names.size());
    const std::string_view name = names.substr(begin, end - begin);
    const auto it = named(name);
    if (it == all.end()) {
      std::string known;
      for (const Variant& v : all) known += (known.empty() ? "" : ", ") + v.name;
      throw std::invalid_argument("unknown variant \"" + std::string(name) + "\" (known: all, baseline, " + known + ")");
    }
    add(*it, add);
    begin = end + 1;
  }
  return chosen;
}

std::vector<sweep::Distribution> start_uncertainty() {
  return sweep::parse_distributions(
      "plant.init.target.dx = uniform 0.008 0.012\n"
      "plant.init.target.dy = uniform -0.001 0.001\n"
      "plant.init.target.omega = uniform 2.85 3.15\n",
      "the start's uncertainty");
}

std::string start_uncertainty_description() {
  std::string text;
  for (const sweep::Distribution& d : start_uncertainty()) {
    char range[96];
    const char* form = d.kind == sweep::DistributionKind::uniform ? " uniform in [%g, %g]"
                       : d.kind == sweep::DistributionKind::normal ? " normal (mu %g, sigma %g)"
                                                                    : " lognormal (mu %g, sigma %g)";
    std::snprintf(range, sizeof range, form, d.a, d.b);
    text += (text.empty() ? "" : ", ") + d.parameter->name + range;
  }
  return text;
}

}  // namespace dualcap::reproduction
