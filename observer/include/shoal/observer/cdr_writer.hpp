#pragma once
// Plain little-endian CDR (XCDR1, the encoding ROS 2 and Fast DDS 2.x put on
// the wire): each primitive is aligned to its own size, counted from the end
// of the 4-byte encapsulation header; strings carry their NUL; sequences a
// uint32 element count. Enough to write shoal's messages without the DDS
// type support, so the observer library stays free of the middleware.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shoal::observer {

class CdrWriter {
 public:
  /// Starts the payload with the CDR_LE encapsulation header {0x00, 0x01, 0x00, 0x00}.
  CdrWriter();

  void u8(std::uint8_t v);
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u32(std::uint32_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void u64(std::uint64_t v);
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  void string(std::string_view s);
  /// The element count of a sequence; the caller writes the elements.
  void sequence_size(std::size_t n);

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  void align(std::size_t n);
  void raw(const void* p, std::size_t n);
  std::vector<std::uint8_t> bytes_;
};

}  // namespace shoal::observer
