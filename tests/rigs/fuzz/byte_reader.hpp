#pragma once
// Turns fuzzer bytes into values, the way libFuzzer's FuzzedDataProvider
// does, but without clang's header so the g++ replay build has it too. Once
// the bytes run out every read gives the smallest value, so short inputs are
// valid inputs.

#include <cstddef>
#include <cstdint>
#include <span>

namespace shoal::fuzz {

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  bool empty() const { return pos_ >= bytes_.size(); }
  std::uint8_t byte();
  std::uint32_t u32();
  /// An integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi);
  /// A finite double in [lo, hi], now and then exactly lo, hi or their midpoint.
  double number(double lo, double hi);
  bool flag() { return (byte() & 1u) != 0; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace shoal::fuzz
