/* A ball falling under gravity and bouncing with restitution e: h' = v, v' = -g, and at h = 0
 * the state event v := -e v. The event is located inside fmi2DoStep (bisection on the internal
 * Runge-Kutta step), so a communication step may hold several bounces; the bounce times are
 * outputs, to be compared with the analytic ones. Below v_min the ball comes to rest. */
#include "test_fmu.h"

enum { kH = 0, kV = 1, kH0 = 2, kV0 = 3, kG = 4, kE = 5, kLastBounce = 6, kVMin = 7 }; /* Real */
enum { kBounces = 0 };                                                                   /* Integer */

static const double kMaxInternalStep = 1e-3;

typedef struct {
  fmi2Real h, v, h0, v0, g, e, last_bounce, v_min;
  fmi2Integer bounces;
  int resting;
} Ball;

static void set_defaults(void* m) {
  Ball* b = (Ball*)m;
  b->h0 = 1.0;
  b->v0 = 0.0;
  b->g = 9.81;
  b->e = 0.7;
  b->v_min = 0.1;
  b->h = b->h0;
  b->v = b->v0;
}

static fmi2Status exit_initialization(TestInstance* instance, void* m) {
  Ball* b = (Ball*)m;
  if (!(b->h0 >= 0.0) || !(b->g > 0.0) || !(b->e >= 0.0 && b->e <= 1.0)) {
    test_log(instance, fmi2Error, "logStatusError", "invalid parameters h0=%g g=%g e=%g", b->h0, b->g, b->e);
    return fmi2Error;
  }
  b->h = b->h0;
  b->v = b->v0;
  return fmi2OK;
}

/* One classical Runge-Kutta step of (h, v)' = (v, -g). */
static void rk4(const Ball* b, double h, double v, double dt, double* h_out, double* v_out) {
  const double k1h = v, k1v = -b->g;
  const double k2h = v + 0.5 * dt * k1v, k2v = -b->g;
  const double k3h = v + 0.5 * dt * k2v, k3v = -b->g;
  const double k4h = v + dt * k3v, k4v = -b->g;
  *h_out = h + dt / 6.0 * (k1h + 2.0 * k2h + 2.0 * k3h + k4h);
  *v_out = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

static fmi2Status do_step(TestInstance* instance, void* m, fmi2Real t, fmi2Real step, fmi2Real* reached) {
  (void)reached;
  Ball* b = (Ball*)m;
  double now = t;
  double remaining = step;
  while (remaining > 0.0 && !b->resting) {
    const double dt = remaining < kMaxInternalStep ? remaining : kMaxInternalStep;
    double h1, v1;
    rk4(b, b->h, b->v, dt, &h1, &v1);
    if (h1 >= 0.0) {
      b->h = h1;
      b->v = v1;
      now += dt;
      remaining -= dt;
      continue;
    }
    /* State event h = 0 inside this internal step: bisection on the step length. */
    double lo = 0.0, hi = dt;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * (1.0 + now); ++i) {
      const double mid = 0.5 * (lo + hi);
      double hm, vm;
      rk4(b, b->h, b->v, mid, &hm, &vm);
      if (hm > 0.0) lo = mid;
      else hi = mid;
    }
    const double tau = 0.5 * (lo + hi);
    double he, ve;
    rk4(b, b->h, b->v, tau, &he, &ve);
    (void)he;
    b->h = 0.0;
    b->v = -b->e * ve;
    b->bounces += 1;
    b->last_bounce = now + tau;
    test_log(instance, fmi2OK, "logEvents", "bounce %d at t=%.17g", b->bounces, b->last_bounce);
    if (b->v < b->v_min) {
      b->v = 0.0;
      b->resting = 1;
    }
    now += tau;
    remaining -= tau;
  }
  return fmi2OK;
}

static fmi2Status get_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real* value) {
  const Ball* b = (const Ball*)m;
  const int init = test_in_initialization(instance);
  switch (vr) {
    case kH: *value = init ? b->h0 : b->h; return fmi2OK;
    case kV: *value = init ? b->v0 : b->v; return fmi2OK;
    case kH0: *value = b->h0; return fmi2OK;
    case kV0: *value = b->v0; return fmi2OK;
    case kG: *value = b->g; return fmi2OK;
    case kE: *value = b->e; return fmi2OK;
    case kLastBounce: *value = b->last_bounce; return fmi2OK;
    case kVMin: *value = b->v_min; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status set_real(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Real value) {
  (void)instance;
  Ball* b = (Ball*)m;
  switch (vr) {
    case kH0: b->h0 = value; return fmi2OK;
    case kV0: b->v0 = value; return fmi2OK;
    case kG: b->g = value; return fmi2OK;
    case kE: b->e = value; return fmi2OK;
    case kVMin: b->v_min = value; return fmi2OK;
    default: return fmi2Error;
  }
}

static fmi2Status get_integer(TestInstance* instance, void* m, fmi2ValueReference vr, fmi2Integer* value) {
  (void)instance;
  if (vr != kBounces) return fmi2Error;
  *value = ((const Ball*)m)->bounces;
  return fmi2OK;
}

const TestModel test_model = {
    .guid = "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151002}",
    .model_size = sizeof(Ball),
    .set_defaults = set_defaults,
    .exit_initialization = exit_initialization,
    .get_real = get_real,
    .get_integer = get_integer,
    .set_real = set_real,
    .do_step = do_step,
};
