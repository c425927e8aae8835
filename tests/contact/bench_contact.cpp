// Cost of one contact evaluation, the call the contact unit makes per tip per step.
#include <benchmark/benchmark.h>

#include "dualcap/contact/tip_contact.hpp"

namespace {

using dualcap::BodyState2;
using dualcap::contact::ContactParameters;
using dualcap::contact::evaluate_tip_contact;

void run(benchmark::State& state, double centre_distance) {
  const ContactParameters params;
  BodyState2 tip;
  tip.velocity = {0.1, 0.0};
  tip.angular_velocity = 0.2;
  BodyState2 target;
  target.position = {centre_distance * 0.8, centre_distance * 0.6};
  target.angular_velocity = 3.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tip);
    benchmark::DoNotOptimize(target);
    benchmark::DoNotOptimize(evaluate_tip_contact(params, tip, target));
  }
}

void BM_TipContactApart(benchmark::State& state) { run(state, 0.25); }
void BM_TipContactInContact(benchmark::State& state) { run(state, 0.198); }

}  // namespace

BENCHMARK(BM_TipContactApart);
BENCHMARK(BM_TipContactInContact);
