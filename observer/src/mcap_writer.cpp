#include "shoal/observer/mcap_writer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace shoal::observer {

namespace {

constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

/// Little-endian field encoding of the MCAP records.
class Fields {
 public:
  void u8(std::uint8_t v) { b_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void string(std::string_view s) {
    u32(checked32(s.size()));
    b_.insert(b_.end(), s.begin(), s.end());
  }
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    b_.insert(b_.end(), c, c + n);
  }
  /// Map<string,string>: uint32 byte length, then key/value strings.
  void string_map(const std::map<std::string, std::string>& m) {
    Fields inner;
    for (const auto& [k, v] : m) {
      inner.string(k);
      inner.string(v);
    }
    u32(checked32(inner.b_.size()));
    bytes(inner.b_.data(), inner.b_.size());
  }
  std::vector<std::uint8_t>& data() { return b_; }

  static std::uint32_t checked32(std::size_t n) {
    if (n > UINT32_MAX) throw std::length_error("MCAP field longer than 4 GiB");
    return static_cast<std::uint32_t>(n);
  }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> b_;
};

}  // namespace

std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n) {
  static const auto table = make_crc_table();
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = ~crc;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFFU] ^ (c >> 8);
  return ~c;
}

McapWriter::McapWriter(const std::filesystem::path& path, std::string_view profile, std::string_view library)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot create " + path.string());
  write_bytes(kMagic.data(), kMagic.size());
  Fields header;
  header.string(profile);
  header.string(library);
  write_record(kHeader, header.data());
}

McapWriter::~McapWriter() {
  if (finished_) return;
  try {
    finish();
  } catch (...) {  // a destructor must not throw; finish() is the checked path
  }
}

void McapWriter::write_bytes(const void* p, std::size_t n) {
  out_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
  crc_ = crc32_update(crc_, p, n);
  offset_ += n;
}

void McapWriter::write_record(std::uint8_t opcode, const std::vector<std::uint8_t>& content) {
  Fields prefix;
  prefix.u8(opcode);
  prefix.u64(content.size());
  write_bytes(prefix.data().data(), prefix.data().size());
  write_bytes(content.data(), content.size());
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  if (schema_records_.size() >= UINT16_MAX) throw std::length_error("MCAP: too many schemas");
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  Fields f;
  f.u16(id);
  f.string(name);
  f.string(encoding);
  f.u32(Fields::checked32(data.size()));
  f.bytes(data.data(), data.size());
  write_record(kSchema, f.data());
  schema_records_.push_back(std::move(f.data()));
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id > schema_records_.size()) throw std::invalid_argument("MCAP: channel refers to an unknown schema");
  if (channel_records_.size() >= UINT16_MAX) throw std::length_error("MCAP: too many channels");
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  Fields f;
  f.u16(id);
  f.u16(schema_id);
  f.string(topic);
  f.string(message_encoding);
  f.string_map(metadata);
  write_record(kChannel, f.data());
  channel_records_.push_back(std::move(f.data()));
  sequence_.push_back(0);
  return id;
}

void McapWriter::add_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                             const void* data, std::size_t size) {
  if (channel_id >= channel_records_.size()) throw std::invalid_argument("MCAP: message on an unknown channel");
  Fields f;
  f.u16(channel_id);
  f.u32(sequence_[channel_id]++);
  f.u64(log_time_ns);
  f.u64(publish_time_ns);
  f.bytes(data, size);
  write_record(kMessage, f.data());
  if (message_count_ == 0) {
    first_time_ = log_time_ns;
    last_time_ = log_time_ns;
  } else {
    first_time_ = std::min(first_time_, log_time_ns);
    last_time_ = std::max(last_time_, log_time_ns);
  }
  ++message_count_;
  ++channel_counts_[channel_id];
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  Fields data_end;
  data_end.u32(crc_);  // CRC of every byte before the DataEnd record
  write_record(kDataEnd, data_end.data());

  // Summary: records grouped by opcode; each group gets a Summary Offset record.
  crc_ = 0;
  const std::uint64_t summary_start = offset_;
  std::vector<Pending> offsets;
  auto group = [&](std::uint8_t opcode, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) write_record(opcode, r);
    Fields o;
    o.u8(opcode);
    o.u64(start);
    o.u64(offset_ - start);
    offsets.push_back({kSummaryOffset, std::move(o.data())});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  Fields stats;
  stats.u64(message_count_);
  stats.u16(static_cast<std::uint16_t>(schema_records_.size()));
  stats.u32(static_cast<std::uint32_t>(channel_records_.size()));
  stats.u32(0);  // attachments
  stats.u32(0);  // metadata
  stats.u32(0);  // chunks
  stats.u64(first_time_);
  stats.u64(last_time_);
  Fields counts;
  for (const auto& [id, n] : channel_counts_) {
    counts.u16(id);
    counts.u64(n);
  }
  stats.u32(Fields::checked32(counts.data().size()));
  stats.bytes(counts.data().data(), counts.data().size());
  group(kStatistics, {stats.data()});

  const std::uint64_t summary_offset_start = offset_;
  for (const auto& o : offsets) write_record(o.opcode, o.content);

  // Footer: its CRC covers the summary up to and including summary_offset_start.
  Fields footer_head;
  footer_head.u8(kFooter);
  footer_head.u64(8 + 8 + 4);
  footer_head.u64(summary_start);
  footer_head.u64(summary_offset_start);
  write_bytes(footer_head.data().data(), footer_head.data().size());
  Fields footer_crc;
  footer_crc.u32(crc_);
  write_bytes(footer_crc.data().data(), footer_crc.data().size());
  write_bytes(kMagic.data(), kMagic.size());
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

}  // namespace shoal::observer
