/* A unit that cannot step past t_discard: the step that would cross it ends at t_discard and
 * returns fmi2Discard (FMI 2.0.5 section 4.2.3), with fmi2LastSuccessfulTime = t_discard. Its
 * output is its own time. */
#include "test_fmu.h"

enum { kTime = 0, kTDiscard = 1 }; /* Real */

typedef struct {
  fmi2Real time, t_discard;
} Discard;

static void set_defaults(void* m) { ((Discard*)m)->t_discard = 0.5; }

static fmi2Status get_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real* value) {
  (void)instance;
  const Discard* d = (const Discard*)m;
  switch (vr) {
    case kTime: *value = d->time; return fmi2OK;
    case kTDiscard: *value = d->t_discard; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real value) {
  (void)instance;
  if (vr != kTDiscard) return fmi2Error;
  ((Discard*)m)->t_discard = value;
  return fmi2OK;
}

static fmi2Status do_step(TestInstance* instance, void* m, fmi2Real t, fmi2Real h, fmi2Real* reached) {
  Discard* d = (Discard*)m;
  if (t + h > d->t_discard * (1.0 + 1e-12)) {
    d->time = d->t_discard;
    *reached = d->t_discard;
    test_log(instance, fmi2Discard, "logStatusDiscard", "cannot step past t_discard = %g (asked for %g + %g)",
             d->t_discard, t, h);
    return fmi2Discard;
  }
  d->time = t + h;
  return fmi2OK;
}

const TestModel test_model = {
    .guid = "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151004}",
    .model_size = sizeof(Discard),
    .set_defaults = set_defaults,
    .get_real = get_real,
    .set_real = set_real,
    .do_step = do_step,
};
