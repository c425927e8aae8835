#include "dualcap/reproduction/variants.hpp"

#include <algorithm>
#include <stdexcept>

namespace dualcap::reproduction {
namespace {

// The off-centre start the cause variants build on: +10 mm is the smallest offset of the
// probes whose first contact is one-sided in every run of the grid.
constexpr const char* kReferenceOffset = "plant.init.target.dx=0.01";
constexpr const char* kReference = "target_dx_p10mm";

std::vector<Variant> make_variants() {
  return {
      {"table2", "the default reading: Tables 1 and 2 as printed, capture as a held grasp (docs/MODEL.md §5.4)", {}, true, ""},
      {"one_step_rule",
       "the earlier reading of capture: both hands in contact in one communication step (controller.capture.rule = 0)",
       {"controller.capture.rule=0"}, true, "table2"},
      {"hold_0.2s", "the grasp confirmed after 0.2 s of both contacts (default 0.25 s; one impact lasts at most 0.197 s)",
       {"controller.capture.hold_time=0.2"}, false, "table2"},
      {"hold_0.3s", "the grasp confirmed after 0.3 s of both contacts", {"controller.capture.hold_time=0.3"}, false, "table2"},
      {"squeeze_10mm_s", "the hands close in on the target at 10 mm/s (default 20 mm/s)",
       {"controller.capture.squeeze_speed=0.01"}, false, "table2"},
      {"squeeze_40mm_s", "the hands close in on the target at 40 mm/s", {"controller.capture.squeeze_speed=0.04"}, false,
       "table2"},
      {"link3_literal",
       "Table 1's arm-2 link 3 as printed (0.06109 m, docs/MODEL.md §1.4): hand 2 starts 0.8 mm further away",
       {"plant.arm2.link3.length=0.06109"}, false, "table2"},
      {"target_dx_p2mm", "the target 2 mm towards hand 2: a one-sided first contact by hand 2", {"plant.init.target.dx=0.002"}, false, "table2"},
      {"target_dx_p5mm", "the target 5 mm towards hand 2", {"plant.init.target.dx=0.005"}, false, "table2"},
      {"target_dx_p10mm", "the target 10 mm towards hand 2 (the reference off-centre start of the rows below)",
       {kReferenceOffset}, true, "table2"},
      {"target_dx_m10mm", "the target 10 mm towards hand 1: the first hit by the other hand, against the spin",
       {"plant.init.target.dx=-0.01"}, false, "table2"},
      {"target_dx_p20mm", "the target 20 mm towards hand 2", {"plant.init.target.dx=0.02"}, false, "table2"},
      {"target_dy_m10mm",
       "+10 mm along x and 10 mm towards the base: the hands hit above the target's centre (Sec. 6.1.2's "
       "mechanism of the base collision)",
       {kReferenceOffset, "plant.init.target.dy=-0.01"}, false, kReference},
      {"unclamped_normal", "+10 mm, and Eq. (3) unclamped: the damper may pull while the bodies separate",
       {kReferenceOffset, "contact.contact.normal_law=1"}, false, kReference},
      {"link3_com_tip", "+10 mm, and link 3's centre of mass at the tip-sphere centre (the hand's mass at the hand)",
       {kReferenceOffset, "both_arms.link3.com_ratio=1"}, false, kReference},
      {"step_0.5ms", "+10 mm, and a 0.5 ms communication step (half the sample-and-hold delay)",
       {kReferenceOffset, "run.step=0.0005"}, false, kReference},
      {"confluence_offset_rs", "+10 mm, and the confluence point moved out by r_s: the hand arrives touching (docs/MODEL.md §4)",
       {kReferenceOffset, "controller.control.confluence_offset=0.1"}, false, kReference},
      {"rest_speed",
       "+10 mm, and the hand heading for a target slower than 5 mm/s at 0.05 m/s (Eq. 19 commands a speed "
       "proportional to |v_t|)",
       {kReferenceOffset, "controller.control.rest_speed=0.05", "controller.control.rest_velocity=0.005"}, false, kReference},
      {"disc_inertia", "+10 mm, and the target's inertia of a uniform disc (0.01775 kg m2, docs/MODEL.md §1.5)",
       {kReferenceOffset, "plant.target.inertia=0.01775"}, false, kReference},
  };
}

}  // namespace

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
      "plant.init.target.dx = uniform -0.001 0.001\n"
      "plant.init.target.dy = uniform -0.001 0.001\n"
      "plant.init.target.omega = uniform 2.85 3.15\n",
      "the start's uncertainty");
}

}  // namespace dualcap::reproduction
