#pragma once
// A writer of MCAP files (the container Foxglove, rosbag2 and PlotJuggler
// read), after the MCAP specification, major version 0: magic, Header, the
// data section (Schema, Channel and Message records, no chunks), DataEnd with
// the data section's CRC32, a summary section (Schemas, Channels, Statistics)
// indexed by Summary Offset records, Footer with the summary CRC32, magic.
// Messages are written through as they come; the summary is built in memory.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace shoal::observer {

/// CRC-32 (ISO-HDLC, as zlib), continued from `crc` (0 to start).
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n);

class McapWriter {
 public:
  /// Creates `path` and writes the magic and the Header record.
  /// @throws std::runtime_error when the file cannot be written
  McapWriter(const std::filesystem::path& path, std::string_view profile, std::string_view library);
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  /// Finishes the file if finish() was not called (errors are swallowed there).
  ~McapWriter();

  /// Writes a Schema record; returns its id (1, 2, ...).
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// Writes a Channel record; schema_id 0 means no schema. Returns its id (0, 1, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// Writes a Message record; times are nanoseconds. The sequence number counts per channel from 0.
  void add_message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                   const void* data, std::size_t size);

  /// Writes DataEnd, the summary, the summary offsets, Footer and the closing magic.
  /// @throws std::runtime_error when the file cannot be written
  void finish();

 private:
  struct Pending {
    std::uint8_t opcode;
    std::vector<std::uint8_t> content;
  };
  void write_record(std::uint8_t opcode, const std::vector<std::uint8_t>& content);
  void write_bytes(const void* p, std::size_t n);

  std::filesystem::path path_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;
  std::uint32_t crc_ = 0;  ///< running CRC of the section being written
  bool finished_ = false;
  std::vector<std::vector<std::uint8_t>> schema_records_;   ///< copies for the summary
  std::vector<std::vector<std::uint8_t>> channel_records_;
  std::vector<std::uint32_t> sequence_;                     ///< next sequence number by channel id
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_time_ = 0;
  std::uint64_t last_time_ = 0;
};

}  // namespace shoal::observer
