#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::formats::mcap {

// MCAP (https://mcap.dev/spec), the subset gaitdds writes: Header, Schema and
// Channel records in the data section, messages in uncompressed Chunks with
// their Message Index records — one chunk per flush, so a file cut by a
// crash is readable up to its last flush — then Data End, a summary
// (schemas, channels, chunk indexes, statistics) and the Footer, so indexed
// readers (Foxglove) can seek.

struct Schema {
  std::uint16_t id = 0;
  std::string name;      // e.g. "gaitdds::msg::ImuSample"
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // e.g. the IDL text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

// A write that failed: "<file>: <what>: <errno text>", one line.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes one MCAP file. Every call throws McapError naming the file when it
// fails; after an error the writer is closed and further calls throw the same.
class Writer {
 public:
  Writer() = default;
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void open(const std::filesystem::path& path, const std::string& library);
  void add_schema(const Schema& schema);
  void add_channel(const Channel& channel);
  // Adds the message to the current chunk (in memory until the next flush).
  void write(const Message& message);
  // Writes the current chunk and hands everything to the kernel: after this
  // a SIGKILL loses nothing.
  void flush();
  // Writes Data End, the summary and the Footer, syncs and closes.
  void close();

  [[nodiscard]] bool is_open() const { return file_ != nullptr; }
  [[nodiscard]] std::uint64_t bytes_written() const { return offset_ + chunk_.size(); }
  [[nodiscard]] std::uint64_t messages_written() const { return message_count_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time_ns, end_time_ns, offset, length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length, records_size;
  };
  void put(const std::vector<std::uint8_t>& bytes);
  void write_chunk();
  [[noreturn]] void fail(const std::string& what);
  [[noreturn]] void throw_closed() const;

  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  std::string error_;
  std::uint64_t offset_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
  std::vector<std::uint8_t> chunk_;  // Message records of the chunk being filled
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_message_index_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_log_time_ns_ = 0;
  std::uint64_t last_log_time_ns_ = 0;
};

// What a reader found in a file.
struct Contents {
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Message> messages;
  bool complete = false;   // Footer and trailing magic present
  std::string truncation;  // why reading stopped early ("" if complete)
};

// Reads the data section record by record, as a streaming reader does, so a
// file cut by a crash yields every whole record before the cut (complete =
// false, truncation says where). Throws std::runtime_error "<file>: <problem>"
// for what is not MCAP at all (bad magic) or a message on an unknown channel.
[[nodiscard]] Contents read_file(const std::filesystem::path& path);

}  // namespace gaitdds::offline::formats::mcap
