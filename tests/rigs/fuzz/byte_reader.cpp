#include "byte_reader.hpp"

#include <algorithm>

namespace shoal::fuzz {

std::uint8_t ByteReader::byte() { return pos_ < bytes_.size() ? bytes_[pos_++] : 0; }

std::uint32_t ByteReader::u32() {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
  return v;
}

std::int64_t ByteReader::integer(std::int64_t lo, std::int64_t hi) {
  if (hi <= lo) return lo;
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  const std::uint64_t raw = (static_cast<std::uint64_t>(u32()) << 32) | u32();
  return lo + static_cast<std::int64_t>(span == 0 ? raw : raw % span);
}

double ByteReader::number(double lo, double hi) {
  // Edges matter most (zero distances, sizes at their limits): give them a share.
  switch (byte() % 16) {
    case 0: return lo;
    case 1: return hi;
    case 2: return lo + 0.5 * (hi - lo);
    default: break;
  }
  const double unit = static_cast<double>(u32()) / 4294967295.0;
  return std::clamp(lo + unit * (hi - lo), lo, hi);
}

}  // namespace shoal::fuzz
