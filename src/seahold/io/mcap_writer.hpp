#pragma once
// A small MCAP writer (https://mcap.dev/spec, format version 0): what Foxglove opens.
//
//   magic "\x89MCAP0\r\n" | Header | Schema* | Channel* | (Chunk | Message Index*)* | Data End |
//   summary section: Schema* Channel* Statistics Chunk Index* | Summary Offset* | Footer | magic
//
// Records are opcode (u8), content length (u64), content; integers little-endian, strings and
// byte arrays u32-length-prefixed (a chunk's records u64), maps and arrays u32 byte-length
// prefixed. Messages go into uncompressed chunks (compression "") of about chunk_bytes each;
// each chunk is followed by one Message Index per channel (log time -> offset of the message in
// the chunk's records) and listed in a Chunk Index of the summary. CRC-32 (ISO-HDLC, as zlib)
// covers each chunk's records, the data section (Data End) and the summary (Footer).
//
// Output goes through AtomicFile: run.mcap appears only when close() completes it. Memory is
// one chunk plus one Chunk Index per chunk written (bytes, not messages: flat in run length
// for any run seahold makes).
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "seahold/io/atomic_file.hpp"

namespace seahold::io {

/// CRC-32/ISO-HDLC (polynomial 0x04C11DB7 reflected, as zlib's crc32); crc: the running value.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

struct McapWriterOptions {
  std::string profile;                  ///< Header.profile ("" : none)
  std::string library = "seahold";      ///< Header.library
  std::size_t chunk_bytes = 1 << 20;    ///< a chunk is closed once its records pass this size
};

class McapWriter {
 public:
  explicit McapWriter(const std::filesystem::path& path, McapWriterOptions options = {});
  ~McapWriter() = default;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema (encoding e.g. "jsonschema"); returns its id (1, 2, ...).
  std::uint16_t addSchema(std::string name, std::string encoding, std::string data);
  /// A channel (message_encoding e.g. "json") on a schema id from addSchema; returns its id.
  std::uint16_t addChannel(std::uint16_t schema_id, std::string topic, std::string message_encoding);
  /// One message; log_time_ns is also its publish time.
  void message(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data);
  /// Writes the last chunk, the summary and the footer, and renames the file into place.
  void close();

  std::uint64_t messageCount() const { return message_count_; }

 private:
  struct SchemaRecord { std::uint16_t id; std::string name, encoding, data; };
  struct ChannelRecord { std::uint16_t id, schema_id; std::string topic, encoding; };
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };

  void emit(std::string_view record);
  void flushChunk();

  AtomicFile file_;
  McapWriterOptions options_;
  std::uint64_t offset_ = 0;      ///< bytes written so far
  std::uint32_t data_crc_ = 0;    ///< CRC-32 of the data section so far
  std::vector<SchemaRecord> schemas_;
  std::vector<ChannelRecord> channels_;
  std::string chunk_;  ///< records of the open chunk
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunks_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  bool closed_ = false;
};

}  // namespace seahold::io
