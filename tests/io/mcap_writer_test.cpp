#include "seahold/io/mcap_writer.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>

namespace seahold::io {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

std::uint64_t le(const Bytes& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(b.at(at + static_cast<std::size_t>(i))) << (8 * i);
  return v;
}

struct Record {
  std::uint8_t op;
  std::size_t start, content, length;  ///< offsets of the record and of its content; content length
};

std::vector<Record> records(const Bytes& b, std::size_t from, std::size_t to) {
  std::vector<Record> r;
  for (std::size_t at = from; at < to;) {
    const std::uint8_t op = b.at(at);
    const auto len = static_cast<std::size_t>(le(b, at + 1, 8));
    r.push_back({op, at, at + 9, len});
    at += 9 + len;
    EXPECT_LE(at, to);
  }
  return r;
}

class McapWriterTest : public ::testing::Test {
 protected:
  fs::path path = fs::temp_directory_path() / ("seahold_mcap_test_" + std::to_string(::getpid()) + ".mcap");
  void TearDown() override { fs::remove(path); }
  Bytes read() {
    std::ifstream f(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(f), {});
  }
};

TEST(Crc32, CatalogueCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())), 0xCBF43926u);
  // Running: two halves give the whole.
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(crc32(std::span(p + 4, 5), crc32(std::span(p, 4))), 0xCBF43926u);
}

TEST_F(McapWriterTest, FileStructureIndexesAndChecksumsFollowTheSpec) {
  {
    McapWriter w(path, {.chunk_bytes = 300});
    const auto s = w.addSchema("foxglove.PoseInFrame", "jsonschema", "{}");
    const auto a = w.addChannel(s, "/a", "json");
    const auto b = w.addChannel(s, "/b", "json");
    for (int k = 0; k < 20; ++k) {
      w.message(a, 1000u * static_cast<unsigned>(k), "{\"k\":" + std::to_string(k) + "}");
      if (k % 2 == 0) w.message(b, 1000u * static_cast<unsigned>(k) + 1, "{}");
    }
    EXPECT_FALSE(fs::exists(path)) << "a file that is not closed is not under its name";
    w.close();
  }
  const Bytes f = read();
  const Bytes magic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  ASSERT_GT(f.size(), 16u + 29u);
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), f.begin()));
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), f.end() - 8));

  // Footer: the last record before the magic.
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(f[footer], 0x02);
  const auto summary_start = static_cast<std::size_t>(le(f, footer + 9, 8));
  const auto summary_offset_start = static_cast<std::size_t>(le(f, footer + 17, 8));
  const auto summary_crc = static_cast<std::uint32_t>(le(f, footer + 25, 4));
  EXPECT_EQ(crc32(std::span(f.data() + summary_start, footer + 25 - summary_start)), summary_crc);

  // Data section: header, schema, channels, then chunks each followed by message indexes.
  const auto data = records(f, 8, summary_start);
  ASSERT_GE(data.size(), 5u);
  EXPECT_EQ(data.front().op, 0x01);
  EXPECT_EQ(data.back().op, 0x0F);
  EXPECT_EQ(le(f, data.back().content, 4), crc32(std::span(f.data(), data.back().start)));
  std::map<std::size_t, Record> chunk_at, index_at;
  std::uint64_t messages = 0;
  for (const Record& r : data) {
    if (r.op == 0x06) {
      chunk_at[r.start] = r;
      const std::uint64_t size = le(f, r.content + 16, 8);
      const auto crc = static_cast<std::uint32_t>(le(f, r.content + 24, 4));
      EXPECT_EQ(le(f, r.content + 28, 4), 0u) << "compression is none";
      EXPECT_EQ(le(f, r.content + 32, 8), size);
      const std::size_t recs = r.content + 40;
      EXPECT_EQ(crc32(std::span(f.data() + recs, size)), crc);
      for (const Record& m : records(f, recs, recs + size)) {
        EXPECT_EQ(m.op, 0x05);
        ++messages;
      }
    }
    if (r.op == 0x07) index_at[r.start] = r;
  }
  EXPECT_GT(chunk_at.size(), 1u) << "small chunks: several";
  EXPECT_EQ(messages, 30u);

  // Summary offsets name each group; chunk indexes point at chunks and their message indexes.
  std::map<std::uint8_t, std::pair<std::size_t, std::size_t>> groups;
  for (const Record& r : records(f, summary_offset_start, footer)) {
    ASSERT_EQ(r.op, 0x0E);
    groups[f[r.content]] = {static_cast<std::size_t>(le(f, r.content + 1, 8)), static_cast<std::size_t>(le(f, r.content + 9, 8))};
  }
  for (std::uint8_t op : {0x03, 0x04, 0x0B, 0x08}) {
    ASSERT_TRUE(groups.count(op)) << int(op);
    for (const Record& r : records(f, groups[op].first, groups[op].first + groups[op].second)) EXPECT_EQ(r.op, op);
  }
  const Record stats = records(f, groups[0x0B].first, groups[0x0B].first + groups[0x0B].second).at(0);
  EXPECT_EQ(le(f, stats.content, 8), 30u);       // message_count
  EXPECT_EQ(le(f, stats.content + 8, 2), 1u);    // schema_count
  EXPECT_EQ(le(f, stats.content + 10, 4), 2u);   // channel_count
  EXPECT_EQ(le(f, stats.content + 22, 4), chunk_at.size());
  EXPECT_EQ(le(f, stats.content + 26, 8), 0u);      // message_start_time
  EXPECT_EQ(le(f, stats.content + 34, 8), 19000u);  // message_end_time
  std::size_t indexed = 0;
  for (const Record& ci : records(f, groups[0x08].first, groups[0x08].first + groups[0x08].second)) {
    const auto chunk_start = static_cast<std::size_t>(le(f, ci.content + 16, 8));
    ASSERT_TRUE(chunk_at.count(chunk_start));
    EXPECT_EQ(le(f, ci.content + 24, 8), 9 + chunk_at[chunk_start].length);
    const auto map_bytes = static_cast<std::size_t>(le(f, ci.content + 32, 4));
    for (std::size_t e = 0; e < map_bytes; e += 10) {
      const auto off = static_cast<std::size_t>(le(f, ci.content + 36 + e + 2, 8));
      ASSERT_TRUE(index_at.count(off));
      // Each entry of the message index is (log_time, offset in the chunk's records) of a message
      // of that channel.
      const Record& mi = index_at[off];
      const std::uint64_t channel = le(f, mi.content, 2);
      EXPECT_EQ(channel, le(f, ci.content + 36 + e, 2));
      const auto n = static_cast<std::size_t>(le(f, mi.content + 2, 4));
      const std::size_t recs = chunk_at[chunk_start].content + 40;
      for (std::size_t k = 0; k < n; k += 16) {
        const std::uint64_t t = le(f, mi.content + 6 + k, 8);
        const auto at = recs + static_cast<std::size_t>(le(f, mi.content + 6 + k + 8, 8));
        EXPECT_EQ(f[at], 0x05);
        EXPECT_EQ(le(f, at + 9, 2), channel);
        EXPECT_EQ(le(f, at + 9 + 6, 8), t);
        ++indexed;
      }
    }
  }
  EXPECT_EQ(indexed, 30u);
}

}  // namespace
}  // namespace seahold::io
