// libFuzzer entry point of the parameter_set harness (harnesses.hpp).
#include "harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualcap::fuzz::parameter_set({data, size});
  return 0;
}
