#include "oscillator.hpp"

#include <cmath>
#include <string>

#include "dualcap/field_error.hpp"

namespace dualcap::test {

void OscillatorParameters::validate() const {
  auto require = [](bool ok, const char* field, double value, const char* rule) {
    if (!ok) {
      throw FieldError(field, rule, value);
    }
  };
  require(std::isfinite(mass) && mass > 0.0, "mass", mass, "finite and > 0");
  require(std::isfinite(stiffness) && stiffness >= 0.0, "stiffness", stiffness, "finite and >= 0");
  require(std::isfinite(damping) && damping >= 0.0, "damping", damping, "finite and >= 0");
  require(substeps >= 1, "substeps", substeps, ">= 1");
}

OscillatorState advance(const OscillatorParameters& p, const OscillatorState& s, double force,
                        double duration) {
  const double h = duration / p.substeps;
  auto accel = [&](double x, double v) { return (force - p.damping * v - p.stiffness * x) / p.mass; };
  OscillatorState y = s;
  for (int i = 0; i < p.substeps; ++i) {
    const double k1x = y.v, k1v = accel(y.x, y.v);
    const double k2x = y.v + 0.5 * h * k1v, k2v = accel(y.x + 0.5 * h * k1x, y.v + 0.5 * h * k1v);
    const double k3x = y.v + 0.5 * h * k2v, k3v = accel(y.x + 0.5 * h * k2x, y.v + 0.5 * h * k2v);
    const double k4x = y.v + h * k3v, k4v = accel(y.x + h * k3x, y.v + h * k3v);
    y.x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    y.v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return y;
}

double oscillator_energy(const OscillatorParameters& p, const OscillatorState& s) {
  return 0.5 * p.mass * s.v * s.v + 0.5 * p.stiffness * s.x * s.x;
}

}  // namespace dualcap::test
