// libFuzzer entry point of the system_structure harness (harnesses.hpp).
#include "harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dualcap::fuzz::system_structure({data, size});
  return 0;
}
