#include "seahold/io/mcap_writer.hpp"

#include <algorithm>
#include <array>

#include "seahold/core/error.hpp"

namespace seahold::io {

namespace {

constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};

/// Little-endian serialisation of record fields (a std::string as the byte buffer).
struct Bytes {
  std::string b;
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void u8(std::uint8_t v) { b.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(std::string_view s) { b.append(s); }
  void str(std::string_view s) { u32(static_cast<std::uint32_t>(s.size())); raw(s); }
};

std::span<const std::uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

/// opcode | length | content
std::string record(std::uint8_t op, const Bytes& content) {
  Bytes r;
  r.u8(op);
  r.u64(content.b.size());
  r.raw(content.b);
  return std::move(r.b);
}

const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

std::string schemaRecord(std::uint16_t id, const std::string& name, const std::string& enc, const std::string& data) {
  Bytes c;
  c.u16(id);
  c.str(name);
  c.str(enc);
  c.str(data);
  return record(kSchema, c);
}

std::string channelRecord(std::uint16_t id, std::uint16_t schema, const std::string& topic, const std::string& enc) {
  Bytes c;
  c.u16(id);
  c.u16(schema);
  c.str(topic);
  c.str(enc);
  c.u32(0);  // metadata: an empty map
  return record(kChannel, c);
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  const auto& t = crcTable();
  crc = ~crc;
  for (std::uint8_t b : bytes) crc = t[(crc ^ b) & 0xff] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterOptions options)
    : file_(path), options_(std::move(options)) {
  emit(std::string_view(reinterpret_cast<const char*>(kMagic.data()), kMagic.size()));
  Bytes h;
  h.str(options_.profile);
  h.str(options_.library);
  emit(record(kHeader, h));
}

void McapWriter::emit(std::string_view r) {
  file_.write(r);
  data_crc_ = crc32(bytesOf(r), data_crc_);
  offset_ += r.size();
}

std::uint16_t McapWriter::addSchema(std::string name, std::string encoding, std::string data) {
  SEAHOLD_CHECK(!closed_ && schemas_.size() < 65535, "McapWriter::addSchema after close or beyond 65535 schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  emit(schemaRecord(id, name, encoding, data));
  schemas_.push_back({id, std::move(name), std::move(encoding), std::move(data)});
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, std::string topic, std::string encoding) {
  SEAHOLD_CHECK(!closed_ && schema_id >= 1 && schema_id <= schemas_.size(), "McapWriter::addChannel: unknown schema");
  const auto id = static_cast<std::uint16_t>(channels_.size());
  emit(channelRecord(id, schema_id, topic, encoding));
  channels_.push_back({id, schema_id, std::move(topic), std::move(encoding)});
  return id;
}

void McapWriter::message(std::uint16_t channel_id, std::uint64_t t_ns, std::string_view data) {
  SEAHOLD_CHECK(!closed_ && channel_id < channels_.size(), "McapWriter::message: unknown channel");
  if (chunk_.empty()) chunk_start_ = chunk_end_ = t_ns;
  chunk_start_ = std::min(chunk_start_, t_ns);
  chunk_end_ = std::max(chunk_end_, t_ns);
  chunk_index_[channel_id].emplace_back(t_ns, chunk_.size());
  Bytes c;
  c.u16(channel_id);
  c.u32(sequence_[channel_id]++);
  c.u64(t_ns);  // log_time
  c.u64(t_ns);  // publish_time
  c.raw(data);
  chunk_ += record(kMessage, c);
  if (message_count_ == 0) start_time_ = end_time_ = t_ns;
  start_time_ = std::min(start_time_, t_ns);
  end_time_ = std::max(end_time_, t_ns);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  Bytes c;
  c.u64(chunk_start_);
  c.u64(chunk_end_);
  c.u64(chunk_.size());      // uncompressed_size
  c.u32(crc32(bytesOf(chunk_)));  // uncompressed_crc
  c.str("");                 // compression: none
  c.u64(chunk_.size());
  c.raw(chunk_);
  const auto chunk = record(kChunk, c);
  ChunkIndex ci{chunk_start_, chunk_end_, offset_, chunk.size(), 0, chunk_.size(), {}};
  emit(chunk);
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Bytes m;
    m.u16(channel);
    m.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) m.u64(t), m.u64(off);
    ci.index_offsets[channel] = offset_;
    emit(record(kMessageIndex, m));
  }
  ci.index_length = offset_ - index_start;
  chunks_.push_back(std::move(ci));
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  SEAHOLD_CHECK(!closed_, "McapWriter::close twice");
  flushChunk();
  Bytes de;
  de.u32(data_crc_);
  emit(record(kDataEnd, de));

  // Summary: groups of records, each listed by a Summary Offset.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::string summary;
  std::vector<std::array<std::uint64_t, 3>> groups;  // opcode, start, length
  auto group = [&](std::uint8_t op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& r : records) summary += r;
    groups.push_back({op, start, summary_start + summary.size() - start});
  };
  std::vector<std::string> rs;
  for (const auto& s : schemas_) rs.push_back(schemaRecord(s.id, s.name, s.encoding, s.data));
  group(kSchema, rs);
  rs.clear();
  for (const auto& ch : channels_) rs.push_back(channelRecord(ch.id, ch.schema_id, ch.topic, ch.encoding));
  group(kChannel, rs);
  Bytes st;
  st.u64(message_count_);
  st.u16(static_cast<std::uint16_t>(schemas_.size()));
  st.u32(static_cast<std::uint32_t>(channels_.size()));
  st.u32(0);  // attachments
  st.u32(0);  // metadata
  st.u32(static_cast<std::uint32_t>(chunks_.size()));
  st.u64(start_time_);
  st.u64(end_time_);
  st.u32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [id, n] : channel_counts_) st.u16(id), st.u64(n);
  group(kStatistics, {record(kStatistics, st)});
  rs.clear();
  for (const auto& ci : chunks_) {
    Bytes c;
    c.u64(ci.start_time);
    c.u64(ci.end_time);
    c.u64(ci.offset);
    c.u64(ci.length);
    c.u32(static_cast<std::uint32_t>(ci.index_offsets.size() * 10));
    for (const auto& [id, off] : ci.index_offsets) c.u16(id), c.u64(off);
    c.u64(ci.index_length);
    c.str("");
    c.u64(ci.size);  // compressed_size = uncompressed_size (no compression)
    c.u64(ci.size);
    rs.push_back(record(kChunkIndex, c));
  }
  group(kChunkIndex, rs);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, start, length] : groups) {
    Bytes so;
    so.u8(static_cast<std::uint8_t>(op));
    so.u64(start);
    so.u64(length);
    summary += record(kSummaryOffset, so);
  }
  // Footer: the CRC covers the summary and the footer up to summary_offset_start.
  Bytes footer;
  footer.u8(kFooter);
  footer.u64(8 + 8 + 4);
  footer.u64(summary_start);
  footer.u64(summary_offset_start);
  summary_crc = crc32(bytesOf(summary));
  summary_crc = crc32(bytesOf(footer.b), summary_crc);
  footer.u32(summary_crc);
  summary += footer.b;
  summary.append(reinterpret_cast<const char*>(kMagic.data()), kMagic.size());
  emit(summary);
  file_.commit();
  closed_ = true;
}

}  // namespace seahold::io
