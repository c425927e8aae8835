// libFuzzer entry point of the input_csv harness (harnesses.hpp).
#include "harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualcap::fuzz::input_csv({data, size});
  return 0;
}
