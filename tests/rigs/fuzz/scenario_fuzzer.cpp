// libFuzzer entry of the scenario target (clang -fsanitize=fuzzer).
#include <cstddef>
#include <cstdint>

#include "scenario_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return shoal::fuzz::scenario_target(data, size);
}
