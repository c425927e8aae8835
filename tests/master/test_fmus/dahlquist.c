/* Dahlquist's test equation x' = -k x, x(0) = x0, one classical Runge-Kutta step per
 * communication step: x(t) = x0 exp(-k t) is the analytic answer, and the error must fall as
 * h^4 when the master halves its step. */
#include "test_fmu.h"

enum { kX = 0, kX0 = 1, kK = 2 }; /* value references (Real) */

typedef struct {
  fmi2Real x, x0, k;
} Dahlquist;

static void set_defaults(void* m) {
  Dahlquist* d = (Dahlquist*)m;
  d->x0 = 1.0;
  d->k = 1.0;
  d->x = d->x0;
}

static fmi2Status exit_initialization(TestInstance* instance, void* m) {
  (void)instance;
  Dahlquist* d = (Dahlquist*)m;
  d->x = d->x0;
  return fmi2OK;
}

static fmi2Status get_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real* value) {
  const Dahlquist* d = (const Dahlquist*)m;
  switch (vr) {
    case kX: *value = test_in_initialization(instance) ? d->x0 : d->x; return fmi2OK;
    case kX0: *value = d->x0; return fmi2OK;
    case kK: *value = d->k; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real value) {
  (void)instance;
  Dahlquist* d = (Dahlquist*)m;
  switch (vr) {
    case kX0: d->x0 = value; return fmi2OK;
    case kK: d->k = value; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status do_step(TestInstance* instance, void* m, fmi2Real t, fmi2Real h, fmi2Real* reached) {
  (void)instance;
  (void)t;
  (void)reached;
  Dahlquist* d = (Dahlquist*)m;
  const double k1 = -d->k * d->x;
  const double k2 = -d->k * (d->x + 0.5 * h * k1);
  const double k3 = -d->k * (d->x + 0.5 * h * k2);
  const double k4 = -d->k * (d->x + h * k3);
  d->x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return fmi2OK;
}

const TestModel test_model = {
    .guid = "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151001}",
    .model_size = sizeof(Dahlquist),
    .set_defaults = set_defaults,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .set_real = set_real,
    .do_step = do_step,
};
