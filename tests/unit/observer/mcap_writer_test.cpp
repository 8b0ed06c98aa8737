// The MCAP writer's bytes against the MCAP specification: magic, record
// framing, DataEnd and Footer CRCs, summary offsets. The reference reader
// checks whole recordings in tests/integration/viz/mcap_reference_reader.sh.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shoal/observer/mcap_writer.hpp"

namespace shoal::observer {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t le(const std::vector<std::uint8_t>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t{b.at(at + i)} << (8 * i);
  return v;
}

struct Record {
  std::uint8_t opcode;
  std::size_t at;      ///< offset of the opcode
  std::size_t length;  ///< content length
};

/// Walks the records between the two magics; fails the test on a bad frame.
std::vector<Record> records(const std::vector<std::uint8_t>& b) {
  std::vector<Record> out;
  std::size_t at = 8;
  while (at + 9 <= b.size() - 8) {
    const Record r{b[at], at, static_cast<std::size_t>(le(b, at + 1, 8))};
    EXPECT_LE(at + 9 + r.length, b.size() - 8) << "record at " << at << " runs past the end";
    out.push_back(r);
    at += 9 + r.length;
  }
  EXPECT_EQ(at, b.size() - 8) << "records do not end at the closing magic";
  return out;
}

fs::path temp_file(const std::string& name) { return fs::temp_directory_path() / ("shoal_mcap_test_" + name); }

TEST(McapCrc32, GivenTheCheckStringThenTheCrcIsTheStandardOne) {
  EXPECT_EQ(crc32_update(0, "123456789", 9), 0xCBF43926U);
  // Continued in two parts it is the same.
  EXPECT_EQ(crc32_update(crc32_update(0, "1234", 4), "56789", 5), 0xCBF43926U);
}

TEST(McapWriter, GivenMessagesThenTheFileIsFramedAndEveryOffsetAndCrcHolds) {
  const fs::path path = temp_file("framed.mcap");
  {
    McapWriter w(path, "", "shoal test");
    const auto schema = w.add_schema("shoal_msgs/msg/Arena", "ros2msg", "float64 width\nfloat64 height\n");
    const auto channel = w.add_channel(schema, "/arena", "cdr", {{"k", "v"}});
    const std::uint8_t payload[] = {0, 1, 0, 0, 42};
    w.add_message(channel, 5, 5, payload, sizeof payload);
    w.add_message(channel, 3, 4, payload, sizeof payload);
    w.finish();
  }
  const auto b = slurp(path);
  fs::remove(path);
  const std::vector<std::uint8_t> magic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
  ASSERT_GT(b.size(), 16U);
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), b.begin()));
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), b.end() - 8));

  const auto recs = records(b);
  std::vector<std::uint8_t> ops;
  for (const auto& r : recs) ops.push_back(r.opcode);
  // Header, Schema, Channel, 2 Messages, DataEnd | Schema, Channel, Statistics | 3 Summary Offsets | Footer.
  EXPECT_EQ(ops, (std::vector<std::uint8_t>{1, 3, 4, 5, 5, 15, 3, 4, 11, 14, 14, 14, 2}));

  const Record& data_end = recs[5];
  EXPECT_EQ(le(b, data_end.at + 9, 4), crc32_update(0, b.data(), data_end.at)) << "data section CRC";
  const Record& footer = recs.back();
  ASSERT_EQ(footer.length, 20U);
  const auto summary_start = le(b, footer.at + 9, 8);
  const auto summary_offset_start = le(b, footer.at + 17, 8);
  EXPECT_EQ(summary_start, recs[6].at);
  EXPECT_EQ(summary_offset_start, recs[9].at);
  EXPECT_EQ(le(b, footer.at + 25, 4), crc32_update(0, b.data() + summary_start, footer.at + 25 - summary_start))
      << "summary CRC covers the summary through summary_offset_start";

  // Each Summary Offset names its group's opcode, start and length.
  for (std::size_t k = 9; k < 12; ++k) {
    const auto opcode = b[recs[k].at + 9];
    const auto start = le(b, recs[k].at + 10, 8);
    const auto length = le(b, recs[k].at + 18, 8);
    const Record& group = recs[6 + (k - 9)];
    EXPECT_EQ(opcode, group.opcode);
    EXPECT_EQ(start, group.at);
    EXPECT_EQ(length, 9 + group.length);
  }
  // Statistics: 2 messages, 1 schema, 1 channel, times 3..5, channel 0 has 2.
  const std::size_t s = recs[8].at + 9;
  EXPECT_EQ(le(b, s, 8), 2U);
  EXPECT_EQ(le(b, s + 8, 2), 1U);
  EXPECT_EQ(le(b, s + 10, 4), 1U);
  EXPECT_EQ(le(b, s + 26, 8), 3U);
  EXPECT_EQ(le(b, s + 34, 8), 5U);
  EXPECT_EQ(le(b, s + 42, 4), 10U);  // map byte length: one uint16 + uint64 entry
  EXPECT_EQ(le(b, s + 46, 2), 0U);
  EXPECT_EQ(le(b, s + 48, 8), 2U);

  // The second message: channel 0, sequence 1, log 3, publish 4, then its 5 bytes.
  const Record& m = recs[4];
  EXPECT_EQ(m.length, 2U + 4 + 8 + 8 + 5);
  EXPECT_EQ(le(b, m.at + 9, 2), 0U);
  EXPECT_EQ(le(b, m.at + 11, 4), 1U);
  EXPECT_EQ(le(b, m.at + 15, 8), 3U);
  EXPECT_EQ(le(b, m.at + 23, 8), 4U);
  EXPECT_EQ(b[m.at + 31 + 4], 42);
}

TEST(McapWriter, GivenNoMessagesThenTheFileIsStillComplete) {
  const fs::path path = temp_file("empty.mcap");
  { McapWriter w(path, "", "shoal test"); }  // the destructor finishes it
  const auto b = slurp(path);
  fs::remove(path);
  const auto recs = records(b);
  ASSERT_GE(recs.size(), 3U);
  EXPECT_EQ(recs.front().opcode, 1);
  EXPECT_EQ(recs.back().opcode, 2);
}

TEST(McapWriter, GivenAMessageOnAnUnknownChannelThenItRefuses) {
  const fs::path path = temp_file("refuse.mcap");
  McapWriter w(path, "", "shoal test");
  const std::uint8_t byte = 0;
  EXPECT_THROW(w.add_message(3, 0, 0, &byte, 1), std::invalid_argument);
  EXPECT_THROW(w.add_channel(9, "/x", "cdr"), std::invalid_argument);
  w.finish();
  fs::remove(path);
}

}  // namespace
}  // namespace shoal::observer
