#include "gaitdds/recorder/recording_files.hpp"

#include <spdlog/spdlog.h>

#include <ctime>
#include <system_error>

namespace gaitdds::recorder {

namespace mcap = offline::formats::mcap;

RecordingFiles::RecordingFiles(FileOptions options, std::vector<TopicChannel> channels, std::string idl_text)
    : options_(std::move(options)), channels_(std::move(channels)), idl_text_(std::move(idl_text)) {
  std::lock_guard lock(mutex_);
  open_next_locked();
}

RecordingFiles::~RecordingFiles() { close(); }

std::filesystem::path RecordingFiles::next_path_locked() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  // A recorder restarted within the same second (a crash, the launcher's
  // 0.5 s back-off) must not overwrite the file its predecessor left.
  while (true) {
    char index[16];
    std::snprintf(index, sizeof index, "%03u", file_index_++);
    std::filesystem::path path = options_.output_dir / (options_.file_prefix + "-" + stamp + "-" + index + ".mcap");
    std::error_code ignored;
    if (!std::filesystem::exists(path, ignored)) {
      return path;
    }
  }
}

void RecordingFiles::record_error_locked(const std::string& error) {
  if (error != stats_.last_error) {
    spdlog::error("{}", error);
  }
  stats_.last_error = error;
  stats_.writing = false;
  stats_.current_file.clear();
}

void RecordingFiles::open_next_locked() {
  last_attempt_ = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(options_.output_dir, ec);
  if (ec) {
    record_error_locked(options_.output_dir.string() + ": cannot create the output folder: " + ec.message());
    return;
  }
  const std::filesystem::path path = next_path_locked();
  try {
    writer_.open(path, "gaitdds recorder");
    // One schema per type; schema ids follow the channel ids (1-based).
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      const auto id = static_cast<std::uint16_t>(i + 1);
      writer_.add_schema({id, channels_[i].type_name, "omgidl", idl_text_});
      writer_.add_channel({id, id, channels_[i].topic, "cdr", {}});
    }
    writer_.flush();
  } catch (const mcap::McapError& e) {
    // Nothing was recorded in it: left behind, a file cut inside its header
    // would only be one more unreadable file among the recordings.
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
    record_error_locked(std::string(e.what()) + " (starting a new file; removed it, retrying every " +
                        std::to_string(options_.retry_period.count()) + " ms)");
    return;
  }
  opened_at_ = std::chrono::steady_clock::now();
  stats_.writing = true;
  stats_.current_file = path.string();
  spdlog::info("recording to {}", path.string());
}

void RecordingFiles::close_locked() {
  if (!writer_.is_open()) {
    return;
  }
  try {
    writer_.close();
  } catch (const mcap::McapError& e) {
    record_error_locked(e.what());
    return;
  }
  ++stats_.files_closed;
  spdlog::info("closed {} ({} messages)", stats_.current_file, writer_.messages_written());
  stats_.writing = false;
  stats_.current_file.clear();
}

void RecordingFiles::write(std::size_t channel_index, std::uint32_t sequence, std::uint64_t log_time_ns,
                           std::uint64_t publish_time_ns, std::vector<std::uint8_t> cdr) {
  std::lock_guard lock(mutex_);
  if (!writer_.is_open()) {
    ++stats_.messages_dropped;
    return;
  }
  try {
    writer_.write(
        {static_cast<std::uint16_t>(channel_index + 1), sequence, log_time_ns, publish_time_ns, std::move(cdr)});
  } catch (const mcap::McapError& e) {
    ++stats_.messages_dropped;
    record_error_locked(e.what());
    return;
  }
  ++stats_.messages_written;
}

void RecordingFiles::tick() {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (!writer_.is_open()) {
    if (now - last_attempt_ >= options_.retry_period) {
      open_next_locked();
    }
    return;
  }
  try {
    writer_.flush();
  } catch (const mcap::McapError& e) {
    record_error_locked(e.what());
    return;
  }
  if (writer_.bytes_written() >= options_.rotate_bytes || now - opened_at_ >= options_.rotate_after) {
    close_locked();
    open_next_locked();
  }
}

void RecordingFiles::close() {
  std::lock_guard lock(mutex_);
  close_locked();
}

RecordingStats RecordingFiles::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace gaitdds::recorder
