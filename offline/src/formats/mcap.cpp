#include "gaitdds/offline/formats/mcap.hpp"

#include "gaitdds/core/io/crc32.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace gaitdds::offline::formats::mcap {

namespace {

constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kDataEnd = 0x0F,
};

// Little-endian field serialisation of the spec.
class RecordBuilder {
 public:
  explicit RecordBuilder(std::uint8_t opcode) : opcode_(opcode) {}
  template <typename Int>
  RecordBuilder& integer(Int value) {
    for (std::size_t i = 0; i < sizeof(Int); ++i) {
      body_.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(value) >> (8 * i)));
    }
    return *this;
  }
  RecordBuilder& string(const std::string& text) {
    integer(static_cast<std::uint32_t>(text.size()));
    body_.insert(body_.end(), text.begin(), text.end());
    return *this;
  }
  RecordBuilder& bytes(const std::vector<std::uint8_t>& data) {
    body_.insert(body_.end(), data.begin(), data.end());
    return *this;
  }
  RecordBuilder& string_map(const std::map<std::string, std::string>& map) {
    RecordBuilder inner(0);
    for (const auto& [key, value] : map) {
      inner.string(key).string(value);
    }
    integer(static_cast<std::uint32_t>(inner.body_.size()));
    return bytes(inner.body_);
  }
  RecordBuilder& count_map(const std::map<std::uint16_t, std::uint64_t>& map) {
    integer(static_cast<std::uint32_t>(map.size() * (2 + 8)));
    for (const auto& [key, value] : map) {
      integer(key).integer(value);
    }
    return *this;
  }
  [[nodiscard]] std::vector<std::uint8_t> finish() const {
    std::vector<std::uint8_t> record;
    record.reserve(9 + body_.size());
    record.push_back(opcode_);
    for (std::size_t i = 0; i < 8; ++i) {
      record.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(body_.size()) >> (8 * i)));
    }
    record.insert(record.end(), body_.begin(), body_.end());
    return record;
  }

 private:
  std::uint8_t opcode_;
  std::vector<std::uint8_t> body_;
};

std::vector<std::uint8_t> schema_record(const Schema& s) {
  RecordBuilder r(kSchema);
  r.integer(s.id).string(s.name).string(s.encoding).integer(static_cast<std::uint32_t>(s.data.size()));
  return r.bytes(std::vector<std::uint8_t>(s.data.begin(), s.data.end())).finish();
}

std::vector<std::uint8_t> channel_record(const Channel& c) {
  RecordBuilder r(kChannel);
  return r.integer(c.id)
      .integer(c.schema_id)
      .string(c.topic)
      .string(c.message_encoding)
      .string_map(c.metadata)
      .finish();
}

// Reads fields out of one record's content; throws on running past its end.
class FieldReader {
 public:
  FieldReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <typename Int>
  Int integer() {
    need(sizeof(Int));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(Int); ++i) {
      v |= static_cast<std::uint64_t>(data_[at_ + i]) << (8 * i);
    }
    at_ += sizeof(Int);
    return static_cast<Int>(v);
  }
  std::string string() {
    const auto n = integer<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }
  std::map<std::string, std::string> string_map() {
    const auto n = integer<std::uint32_t>();
    need(n);
    FieldReader inner(data_ + at_, n);
    at_ += n;
    std::map<std::string, std::string> map;
    while (inner.at_ < inner.size_) {
      std::string key = inner.string();
      map[key] = inner.string();
    }
    return map;
  }
  std::vector<std::uint8_t> rest() {
    std::vector<std::uint8_t> out(data_ + at_, data_ + size_);
    at_ = size_;
    return out;
  }

 private:
  void need(std::size_t n) const {
    if (at_ + n > size_) {
      throw std::out_of_range("record field runs past the end of its record");
    }
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

Writer::~Writer() {
  if (file_ != nullptr) {
    try {
      close();
    } catch (const McapError&) {
      // The file stays as far as it was flushed; nobody is left to tell.
    }
  }
}

void Writer::fail(const std::string& what) {
  error_ = path_.string() + ": " + what + (errno != 0 ? std::string(": ") + std::strerror(errno) : "");
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  throw McapError(error_);
}

void Writer::throw_closed() const { throw McapError(error_.empty() ? path_.string() + ": not open" : error_); }

void Writer::put(const std::vector<std::uint8_t>& bytes) {
  if (file_ == nullptr) {
    throw_closed();
  }
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    fail("write failed");
  }
  offset_ += bytes.size();
}

void Writer::open(const std::filesystem::path& path, const std::string& library) {
  path_ = path;
  error_.clear();
  errno = 0;
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    fail("cannot create recording");
  }
  offset_ = 0;
  schemas_.clear();
  channels_.clear();
  channel_message_counts_.clear();
  chunk_.clear();
  chunk_message_index_.clear();
  chunk_indexes_.clear();
  message_count_ = 0;
  first_log_time_ns_ = last_log_time_ns_ = 0;
  put(std::vector<std::uint8_t>(kMagic.begin(), kMagic.end()));
  RecordBuilder header(kHeader);
  put(header.string("").string(library).finish());
}

void Writer::add_schema(const Schema& schema) {
  schemas_.push_back(schema);
  put(schema_record(schema));
}

void Writer::add_channel(const Channel& channel) {
  channels_.push_back(channel);
  put(channel_record(channel));
}

void Writer::write(const Message& m) {
  if (file_ == nullptr) {
    throw_closed();
  }
  RecordBuilder r(kMessage);
  r.integer(m.channel_id).integer(m.sequence).integer(m.log_time_ns).integer(m.publish_time_ns).bytes(m.data);
  const std::vector<std::uint8_t> record = r.finish();
  if (chunk_message_index_.empty()) {
    chunk_start_ns_ = chunk_end_ns_ = m.log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, m.log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, m.log_time_ns);
  chunk_message_index_[m.channel_id].emplace_back(m.log_time_ns, chunk_.size());
  chunk_.insert(chunk_.end(), record.begin(), record.end());
  if (message_count_ == 0 || m.log_time_ns < first_log_time_ns_) {
    first_log_time_ns_ = m.log_time_ns;
  }
  last_log_time_ns_ = std::max(last_log_time_ns_, m.log_time_ns);
  ++message_count_;
  ++channel_message_counts_[m.channel_id];
}

void Writer::write_chunk() {
  if (chunk_message_index_.empty()) {
    return;
  }
  const auto* records = reinterpret_cast<const std::byte*>(chunk_.data());
  RecordBuilder chunk(kChunk);
  chunk.integer(chunk_start_ns_)
      .integer(chunk_end_ns_)
      .integer(static_cast<std::uint64_t>(chunk_.size()))
      .integer(io::crc32(std::span<const std::byte>(records, chunk_.size())))
      .string("")
      .integer(static_cast<std::uint64_t>(chunk_.size()))
      .bytes(chunk_);
  ChunkIndex index{chunk_start_ns_, chunk_end_ns_, offset_, 0, {}, 0, chunk_.size()};
  const std::vector<std::uint8_t> chunk_record = chunk.finish();
  index.length = chunk_record.size();
  put(chunk_record);
  const std::uint64_t message_index_start = offset_;
  for (const auto& [channel, entries] : chunk_message_index_) {
    RecordBuilder message_index(kMessageIndex);
    message_index.integer(channel).integer(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [log_time, chunk_offset] : entries) {
      message_index.integer(log_time).integer(chunk_offset);
    }
    index.message_index_offsets[channel] = offset_;
    put(message_index.finish());
  }
  index.message_index_length = offset_ - message_index_start;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_message_index_.clear();
}

void Writer::flush() {
  if (file_ == nullptr) {
    throw_closed();
  }
  write_chunk();
  errno = 0;
  if (std::fflush(file_) != 0) {
    fail("write failed");
  }
}

void Writer::close() {
  if (file_ == nullptr) {
    throw_closed();
  }
  write_chunk();
  RecordBuilder data_end(kDataEnd);
  put(data_end.integer(std::uint32_t{0}).finish());
  const std::uint64_t summary_start = offset_;
  for (const Schema& s : schemas_) {
    put(schema_record(s));
  }
  for (const Channel& c : channels_) {
    put(channel_record(c));
  }
  for (const ChunkIndex& c : chunk_indexes_) {
    RecordBuilder index(kChunkIndex);
    index.integer(c.start_time_ns).integer(c.end_time_ns).integer(c.offset).integer(c.length);
    index.integer(static_cast<std::uint32_t>(c.message_index_offsets.size() * 10));
    for (const auto& [channel, offset] : c.message_index_offsets) {
      index.integer(channel).integer(offset);
    }
    index.integer(c.message_index_length).string("").integer(c.records_size).integer(c.records_size);
    put(index.finish());
  }
  RecordBuilder statistics(kStatistics);
  statistics.integer(message_count_)
      .integer(static_cast<std::uint16_t>(schemas_.size()))
      .integer(static_cast<std::uint32_t>(channels_.size()))
      .integer(std::uint32_t{0})  // attachments
      .integer(std::uint32_t{0})  // metadata
      .integer(static_cast<std::uint32_t>(chunk_indexes_.size()))
      .integer(first_log_time_ns_)
      .integer(last_log_time_ns_)
      .count_map(channel_message_counts_);
  put(statistics.finish());
  RecordBuilder footer(kFooter);
  put(footer.integer(summary_start).integer(std::uint64_t{0}).integer(std::uint32_t{0}).finish());
  put(std::vector<std::uint8_t>(kMagic.begin(), kMagic.end()));
  errno = 0;
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    fail("write failed");
  }
  std::fclose(file_);
  file_ = nullptr;
}

namespace {

// A record's opcode and content, and where it starts.
struct RawRecord {
  std::uint8_t opcode;
  const std::uint8_t* content;
  std::size_t length;
  std::size_t offset;
};

// Splits [data, data + size) into records; stops at the first that is cut
// and says so in `cut` (empty when every byte was used).
std::vector<RawRecord> split_records(const std::uint8_t* data, std::size_t size, std::size_t base_offset,
                                     std::string& cut) {
  std::vector<RawRecord> records;
  std::size_t at = 0;
  while (at < size) {
    if (size - at < 9) {
      cut = "cut after byte " + std::to_string(base_offset + at) + " (no Footer)";
      break;
    }
    FieldReader length_reader(data + at + 1, 8);
    const auto length = length_reader.integer<std::uint64_t>();
    if (length > size - at - 9) {
      cut = "record at byte " + std::to_string(base_offset + at) + " is cut (" + std::to_string(length) +
            " bytes announced, " + std::to_string(size - at - 9) + " present)";
      break;
    }
    records.push_back({data[at], data + at + 9, static_cast<std::size_t>(length), base_offset + at});
    at += 9 + static_cast<std::size_t>(length);
  }
  return records;
}

// Schema, Channel and Message records, at the top level or inside a chunk.
void read_data_record(const RawRecord& r, const std::filesystem::path& path, Contents& contents) {
  FieldReader fields(r.content, r.length);
  if (r.opcode == kSchema) {
    Schema s;
    s.id = fields.integer<std::uint16_t>();
    s.name = fields.string();
    s.encoding = fields.string();
    s.data = fields.string();
    contents.schemas[s.id] = s;
  } else if (r.opcode == kChannel) {
    Channel c;
    c.id = fields.integer<std::uint16_t>();
    c.schema_id = fields.integer<std::uint16_t>();
    c.topic = fields.string();
    c.message_encoding = fields.string();
    c.metadata = fields.string_map();
    contents.channels[c.id] = c;
  } else if (r.opcode == kMessage) {
    Message m;
    m.channel_id = fields.integer<std::uint16_t>();
    m.sequence = fields.integer<std::uint32_t>();
    m.log_time_ns = fields.integer<std::uint64_t>();
    m.publish_time_ns = fields.integer<std::uint64_t>();
    m.data = fields.rest();
    if (!contents.channels.contains(m.channel_id)) {
      throw std::runtime_error(path.string() + ": message at byte " + std::to_string(r.offset) +
                               " on unknown channel " + std::to_string(m.channel_id));
    }
    contents.messages.push_back(std::move(m));
  }
}

void read_chunk(const RawRecord& r, const std::filesystem::path& path, Contents& contents) {
  FieldReader fields(r.content, r.length);
  (void)fields.integer<std::uint64_t>();  // message start time
  (void)fields.integer<std::uint64_t>();  // message end time
  const auto uncompressed_size = fields.integer<std::uint64_t>();
  const auto crc = fields.integer<std::uint32_t>();
  const std::string compression = fields.string();
  const auto records_size = fields.integer<std::uint64_t>();
  const std::vector<std::uint8_t> records = fields.rest();
  const std::string where = path.string() + ": chunk at byte " + std::to_string(r.offset);
  if (!compression.empty()) {
    throw std::runtime_error(where + ": compression '" + compression + "' is not supported");
  }
  if (records.size() != records_size || records_size != uncompressed_size) {
    throw std::runtime_error(where + ": sizes do not match its content");
  }
  if (crc != 0 && io::crc32(std::span<const std::byte>(reinterpret_cast<const std::byte*>(records.data()),
                                                       records.size())) != crc) {
    throw std::runtime_error(where + ": CRC mismatch");
  }
  std::string cut;
  for (const RawRecord& inner : split_records(records.data(), records.size(), 0, cut)) {
    read_data_record(inner, path, contents);
  }
  if (!cut.empty()) {
    throw std::runtime_error(where + ": " + cut);
  }
}

}  // namespace

Contents read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path.string() + ": cannot open MCAP file");
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
    throw std::runtime_error(path.string() + ": not an MCAP file (bad magic)");
  }
  Contents contents;
  std::string cut;
  const std::vector<RawRecord> records =
      split_records(bytes.data() + kMagic.size(), bytes.size() - kMagic.size(), kMagic.size(), cut);
  bool in_summary = false;
  for (const RawRecord& r : records) {
    try {
      if (r.opcode == kFooter) {
        const std::size_t footer_end = r.offset + 9 + r.length;
        contents.complete = bytes.size() - footer_end == kMagic.size() &&
                            std::equal(kMagic.begin(), kMagic.end(), bytes.end() - kMagic.size());
        contents.truncation = contents.complete ? "" : "no trailing magic after the Footer";
        return contents;
      }
      if (r.opcode == kDataEnd) {
        in_summary = true;
      } else if (r.opcode == kChunk && !in_summary) {
        read_chunk(r, path, contents);
      } else if (!in_summary) {
        read_data_record(r, path, contents);
      }
    } catch (const std::out_of_range& e) {
      throw std::runtime_error(path.string() + ": record at byte " + std::to_string(r.offset) + ": " + e.what());
    }
  }
  contents.truncation = cut.empty() ? "ends without a Footer" : cut;
  return contents;
}

}  // namespace gaitdds::offline::formats::mcap
