// libFuzzer entry point of the model_description harness (harnesses.hpp).
#include "harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualcap::fuzz::model_description({data, size});
  return 0;
}
