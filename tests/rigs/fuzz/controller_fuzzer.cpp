// libFuzzer entry of the controller target (clang -fsanitize=fuzzer).
#include <cstddef>
#include <cstdint>

#include "controller_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return shoal::fuzz::controller_target(data, size);
}
