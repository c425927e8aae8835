#include "toy_oscillator.hpp"

std::unique_ptr<dualcap::fmu::Model> dualcap::fmu::create_unit_model() {
  return std::make_unique<dualcap::test::ToyOscillator>();
}
