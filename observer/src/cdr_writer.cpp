#include "shoal/observer/cdr_writer.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace shoal::observer {

namespace {
constexpr std::size_t kHeader = 4;
static_assert(std::endian::native == std::endian::little, "CdrWriter writes host byte order as little-endian");
}  // namespace

CdrWriter::CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}

void CdrWriter::align(std::size_t n) {
  while ((bytes_.size() - kHeader) % n != 0) bytes_.push_back(0);
}

void CdrWriter::raw(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  bytes_.insert(bytes_.end(), b, b + n);
}

void CdrWriter::u8(std::uint8_t v) { bytes_.push_back(v); }

void CdrWriter::u32(std::uint32_t v) {
  align(4);
  raw(&v, 4);
}

void CdrWriter::u64(std::uint64_t v) {
  align(8);
  raw(&v, 8);
}

void CdrWriter::f64(double v) {
  align(8);
  raw(&v, 8);
}

void CdrWriter::string(std::string_view s) {
  if (s.size() >= UINT32_MAX) throw std::length_error("CDR string longer than 4 GiB");
  u32(static_cast<std::uint32_t>(s.size() + 1));
  raw(s.data(), s.size());
  bytes_.push_back(0);
}

void CdrWriter::sequence_size(std::size_t n) {
  if (n > UINT32_MAX) throw std::length_error("CDR sequence longer than 2^32 elements");
  u32(static_cast<std::uint32_t>(n));
}

}  // namespace shoal::observer
