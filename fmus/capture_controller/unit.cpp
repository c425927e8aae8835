#include "capture_controller_unit.hpp"

std::unique_ptr<dualcap::fmu::Model> dualcap::fmu::create_unit_model() {
  return std::make_unique<dualcap::fmus::CaptureControllerUnit>();
}
