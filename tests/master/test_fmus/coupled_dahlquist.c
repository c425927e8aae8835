/* A Dahlquist equation with a coupling input: x' = -k x + c u. Each communication step is
 * integrated exactly for the input held at its value from the start of the step (zero-order
 * hold), x(t+h) = e^{-kh} x + (1 - e^{-kh}) c u / k, so that a system of these units differs from
 * the analytic solution of the coupled ODE by the coupling error alone. The output x depends on
 * no input (a state): the unit has no direct feedthrough. */
#include <math.h>

#include "test_fmu.h"

enum { kX = 0, kU = 1, kX0 = 2, kK = 3, kC = 4 }; /* value references (Real) */

typedef struct {
  fmi2Real x, u, x0, k, c;
} CoupledDahlquist;

static void set_defaults(void* m) {
  CoupledDahlquist* d = (CoupledDahlquist*)m;
  d->x0 = 1.0;
  d->k = 1.0;
  d->c = 0.0;
  d->x = d->x0;
}

static fmi2Status exit_initialization(TestInstance* instance, void* m) {
  CoupledDahlquist* d = (CoupledDahlquist*)m;
  if (!(d->k > 0.0)) {
    test_log(instance, fmi2Error, "logStatusError", "k = %g must be > 0", d->k);
    return fmi2Error;
  }
  d->x = d->x0;
  return fmi2OK;
}

static fmi2Status get_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real* value) {
  const CoupledDahlquist* d = (const CoupledDahlquist*)m;
  switch (vr) {
    case kX: *value = test_in_initialization(instance) ? d->x0 : d->x; return fmi2OK;
    case kU: *value = d->u; return fmi2OK;
    case kX0: *value = d->x0; return fmi2OK;
    case kK: *value = d->k; return fmi2OK;
    case kC: *value = d->c; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real value) {
  (void)instance;
  CoupledDahlquist* d = (CoupledDahlquist*)m;
  switch (vr) {
    case kU: d->u = value; return fmi2OK;
    case kX0: d->x0 = value; return fmi2OK;
    case kK: d->k = value; return fmi2OK;
    case kC: d->c = value; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status do_step(TestInstance* instance, void* m, fmi2Real t, fmi2Real h, fmi2Real* reached) {
  (void)instance;
  (void)t;
  (void)reached;
  CoupledDahlquist* d = (CoupledDahlquist*)m;
  const double decay = exp(-d->k * h);
  d->x = decay * d->x + (1.0 - decay) * d->c * d->u / d->k;
  return fmi2OK;
}

const TestModel test_model = {
    .guid = "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151005}",
    .model_size = sizeof(CoupledDahlquist),
    .set_defaults = set_defaults,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .set_real = set_real,
    .do_step = do_step,
};
