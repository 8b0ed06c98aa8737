// libFuzzer entry of the params target (clang -fsanitize=fuzzer).
#include <cstddef>
#include <cstdint>

#include "scenario_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return shoal::fuzz::params_target(data, size);
}
