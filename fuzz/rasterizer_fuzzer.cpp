// libFuzzer entry point for fuzz_rasterizer (fuzz_targets.hpp); built by fuzz/CMakeLists.txt with clang.
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return glass::fuzz::fuzz_rasterizer(data, size);
}
