// libFuzzer entry point of the start_value harness (harnesses.hpp).
#include "harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualcap::fuzz::start_value({data, size});
  return 0;
}
