// dualcap accuracy: the co-simulation's coupling error against the monolithic reference, per
// communication step, with the observed order of convergence (README, "Accuracy of the coupling").
#include <array>
#include <cstdio>

#include "arguments.hpp"
#include "dualcap/scenario/coupling_accuracy.hpp"
#include "dualcap/scenario/paper_cases.hpp"

namespace dualcap::cli {
namespace {

constexpr std::array kAccuracyFlags{
    Flag{"--case", "N", Arity::One, "paper case 1, 2 or 3 (default 3)"},
    Flag{"--end", "T", Arity::One, "simulated time per run in s (default 1)"},
    Flag{"--reference-step", "H", Arity::One, "controller period of the reference in s (default 2.5e-5)"},
};

constexpr CommandSyntax kAccuracySyntax{
    "accuracy", "", 0, 0,
    "Measures the coupling error of the sample-and-hold co-simulation against a monolithic\n"
    "reference (contact inside the ODE at tight tolerance) for communication steps of 2, 1, 0.5\n"
    "and 0.25 ms and for 1 ms refined to 0.1 ms in contact: the target's velocity and spin after\n"
    "the first impact, and the capture time.",
    kAccuracyFlags};

void print_error(double e) { std::printf(" %10.3e", e); }
void print_optional(const std::optional<double>& e) {
  e ? print_error(*e) : (void)std::printf(" %10s", "-");
}
void print_order(bool show, double coarse, double fine, double ratio) {
  show ? (void)std::printf(" %5.2f", scenario::observed_order(coarse, fine, ratio))
       : (void)std::printf(" %5s", "");
}

}  // namespace

int accuracy_main(std::span<const std::string_view> words) {
  const Arguments args = parse_arguments(kAccuracySyntax, words);
  if (args.help()) {
    std::fputs(help_text(kAccuracySyntax).c_str(), stdout);
    return 0;
  }
  int number = 3;
  if (const auto n = args.number("--case")) {
    number = static_cast<int>(*n);
    if (number != *n || !scenario::paper_case(number)) throw UsageError("--case takes 1, 2 or 3");
  }
  const scenario::PaperCase c = *scenario::paper_case(number);
  scenario::CouplingStudySettings settings;
  if (const auto end = args.number("--end")) settings.end_time = *end;
  if (const auto h = args.number("--reference-step")) settings.reference_step = *h;

  const direct::Setup s =
      direct::Setup::paper(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
  const scenario::CouplingStudy study = scenario::measure_coupling_error(s, settings);

  const auto& ref = study.reference;
  std::printf("case %d; reference: contact inside the ODE, controller every %g s\n", c.number,
              study.reference_step);
  std::printf("  after the first impact: v_t = (%.9f, %.9f) m/s, w_t = %.9f rad/s; capture at %s\n",
              ref.target_velocity.x(), ref.target_velocity.y(), ref.target_spin,
              ref.capture_time ? (std::to_string(*ref.capture_time) + " s").c_str() : "-");
  std::printf("\ncoupling error (against the reference with the controller at the same step)"
              " | total error (against the fine reference)\n");
  std::printf("%-9s %-9s %10s %5s %10s %5s %10s | %10s %10s %10s\n", "step [s]", "contact",
              "|dv_t|", "order", "|dw_t|", "order", "|dt_cap|", "|dv_t|", "|dw_t|", "|dt_cap|");
  const scenario::CouplingRun* previous = nullptr;
  for (const scenario::CouplingRun& r : study.runs) {
    char contact[16] = "same";
    if (r.contact_step > 0) std::snprintf(contact, sizeof contact, "%g", r.contact_step);
    std::printf("%-9g %-9s", r.step, contact);
    const bool halving = previous && previous->contact_step == 0 && r.contact_step == 0;
    if (r.contact_step > 0) {
      // Its controller also runs at the finer step in contact: no same-step reference exists.
      std::printf(" %10s %5s %10s %5s %10s |", "n/a", "", "n/a", "", "n/a");
      print_error(r.total.velocity);
      print_error(r.total.spin);
      print_optional(r.total.capture_time);
      std::printf("\n");
      previous = &r;
      continue;
    }
    print_error(r.coupling.velocity);
    print_order(halving, previous ? previous->coupling.velocity : 0, r.coupling.velocity,
                previous ? previous->step / r.step : 0);
    print_error(r.coupling.spin);
    print_order(halving, previous ? previous->coupling.spin : 0, r.coupling.spin,
                previous ? previous->step / r.step : 0);
    print_optional(r.coupling.capture_time);
    std::printf(" |");
    print_error(r.total.velocity);
    print_error(r.total.spin);
    print_optional(r.total.capture_time);
    std::printf("\n");
    previous = &r;
  }
  return 0;
}

}  // namespace dualcap::cli
