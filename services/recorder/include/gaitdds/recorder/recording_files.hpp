#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/recorder/recorder_config.hpp"
#include "gaitdds/service/topic_tap.hpp"

namespace gaitdds::recorder {

// One recorded topic: its name and the IDL type of its messages.
using TopicChannel = service::TopicType;

struct RecordingStats {
  std::uint64_t messages_written = 0;
  std::uint64_t messages_dropped = 0;  // arrived while no file could be written
  std::uint64_t files_closed = 0;
  std::string current_file;  // "" while no file is open
  std::string last_error;    // one line naming the file; "" if none yet
  bool writing = false;
};

// The sequence of MCAP files the recorder writes: one schema (the gaitdds
// IDL) and one channel per topic in each, rotated by size and age, flushed
// often enough that a crash loses at most one flush period. A write error
// closes the file, counts what arrives until a new file opens, and retries.
// Thread-safe: DDS listener threads call write(), a timer thread tick().
class RecordingFiles {
 public:
  RecordingFiles(FileOptions options, std::vector<TopicChannel> channels, std::string idl_text);
  ~RecordingFiles();
  RecordingFiles(const RecordingFiles&) = delete;
  RecordingFiles& operator=(const RecordingFiles&) = delete;

  void write(std::size_t channel_index, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::vector<std::uint8_t> cdr);
  // Flushes, rotates when due, and after an error retries once per retry period.
  void tick();
  // Closes the current file properly (summary and footer).
  void close();

  [[nodiscard]] RecordingStats stats() const;

 private:
  void open_next_locked();
  void close_locked();
  void record_error_locked(const std::string& error);
  [[nodiscard]] std::filesystem::path next_path_locked();

  FileOptions options_;
  std::vector<TopicChannel> channels_;
  std::string idl_text_;
  mutable std::mutex mutex_;
  offline::formats::mcap::Writer writer_;
  RecordingStats stats_;
  unsigned file_index_ = 0;
  std::chrono::steady_clock::time_point opened_at_;
  std::chrono::steady_clock::time_point last_attempt_;
};

}  // namespace gaitdds::recorder
