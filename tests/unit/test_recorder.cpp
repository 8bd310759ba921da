// The recorder's file handling: rotation, crash-safe flushing, write errors
// as status instead of crashes, and its configuration errors.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/recorder/recorder.hpp"
#include "gaitdds/recorder/recorder_config.hpp"
#include "gaitdds/recorder/recording_files.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds;
namespace mcap = offline::formats::mcap;

class RecorderFiles : public gaitdds::test::TempDirTest {
 protected:
  recorder::FileOptions options(const std::filesystem::path& dir) {
    recorder::FileOptions o;
    o.output_dir = dir;
    o.file_prefix = "test";
    o.retry_period = std::chrono::milliseconds(10);
    return o;
  }
  static void write_messages(recorder::RecordingFiles& files, int n) {
    for (int i = 0; i < n; ++i) {
      files.write(static_cast<std::size_t>(i % 2), static_cast<std::uint32_t>(i), 1000u + static_cast<unsigned>(i),
                  1000u, std::vector<std::uint8_t>(100, 0x42));
    }
  }
  std::vector<std::filesystem::path> mcap_files(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
  }
  const std::vector<recorder::TopicChannel> channels_{{"gait/imu", "gaitdds::msg::ImuSample"},
                                                      {"gait/phase", "gaitdds::msg::GaitPhaseEstimate"}};
};

TEST_F(RecorderFiles, WritesEveryTopicAsAChannelWithTheIdlSchema) {
  {
    recorder::RecordingFiles files(options(dir_ / "out"), channels_, "module gaitdds { };");
    write_messages(files, 10);
    files.tick();
    EXPECT_TRUE(files.stats().writing);
    EXPECT_EQ(files.stats().messages_written, 10U);
  }  // closes
  const auto written = mcap_files(dir_ / "out");
  ASSERT_EQ(written.size(), 1U);
  EXPECT_EQ(written[0].filename().string().rfind("test-", 0), 0U);
  const mcap::Contents c = mcap::read_file(written[0]);
  EXPECT_TRUE(c.complete);
  ASSERT_EQ(c.channels.size(), 2U);
  EXPECT_EQ(c.channels.at(2).topic, "gait/phase");
  EXPECT_EQ(c.schemas.at(c.channels.at(2).schema_id).name, "gaitdds::msg::GaitPhaseEstimate");
  EXPECT_EQ(c.schemas.at(1).encoding, "omgidl");
  EXPECT_EQ(c.channels.at(1).message_encoding, "cdr");
  EXPECT_EQ(c.messages.size(), 10U);
}

TEST_F(RecorderFiles, RotatesBySizeAndEveryFileIsComplete) {
  auto o = options(dir_ / "out");
  o.rotate_bytes = 2000;
  {
    recorder::RecordingFiles files(o, channels_, "x");
    for (int round = 0; round < 5; ++round) {
      write_messages(files, 20);  // about 2.6 kB per round
      files.tick();
    }
    EXPECT_GE(files.stats().files_closed, 4U);
  }
  std::size_t messages = 0;
  for (const auto& path : mcap_files(dir_ / "out")) {
    const mcap::Contents c = mcap::read_file(path);
    EXPECT_TRUE(c.complete) << path;
    messages += c.messages.size();
  }
  EXPECT_EQ(messages, 100U) << "rotation loses nothing";
}

TEST_F(RecorderFiles, AFlushedFileSurvivesTheProcessDying) {
  recorder::RecordingFiles files(options(dir_ / "out"), channels_, "x");
  write_messages(files, 7);
  files.tick();  // what the timer thread does every flush period
  // Read while still open, as after SIGKILL: no footer, all flushed messages there.
  const mcap::Contents c = mcap::read_file(files.stats().current_file);
  EXPECT_FALSE(c.complete);
  EXPECT_EQ(c.messages.size(), 7U);
}

TEST_F(RecorderFiles, ARecorderRestartedWithinTheSameSecondNeverOverwritesItsPredecessor) {
  const auto o = options(dir_ / "out");
  std::filesystem::create_directories(o.output_dir);
  std::string first;
  {
    recorder::RecordingFiles killed(o, channels_, "x");
    write_messages(killed, 7);
    killed.tick();
    first = killed.stats().current_file;
    recorder::RecordingFiles successor(o, channels_, "x");  // same prefix, same second, index 000 again
    write_messages(successor, 3);
    successor.tick();
    EXPECT_NE(successor.stats().current_file, first);
  }
  EXPECT_EQ(mcap::read_file(first).messages.size(), 7U) << "the first file is intact";
  EXPECT_EQ(mcap_files(dir_ / "out").size(), 2U);
}

TEST_F(RecorderFiles, AnUnwritableFolderIsAStatusNotACrashAndRecordingResumes) {
  std::ofstream(dir_ / "blocker") << "a file where the folder should be";
  recorder::RecordingFiles files(options(dir_ / "blocker" / "out"), channels_, "x");
  write_messages(files, 3);
  recorder::RecordingStats s = files.stats();
  EXPECT_FALSE(s.writing);
  EXPECT_EQ(s.messages_dropped, 3U);
  gaitdds::test::expect_one_line_mentioning(s.last_error, "blocker/out: cannot create the output folder");

  std::filesystem::remove(dir_ / "blocker");  // the disk is back
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  files.tick();
  write_messages(files, 2);
  s = files.stats();
  EXPECT_TRUE(s.writing) << s.last_error;
  EXPECT_EQ(s.messages_written, 2U);
  EXPECT_EQ(s.messages_dropped, 3U);
}

// A full disk as a file-size limit: every write past 4 bytes fails (EFBIG),
// so a new file's header cannot be written, as on a disk with no room left.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previous_signal_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit limited = previous_;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_signal_);
  }

 private:
  rlimit previous_{};
  void (*previous_signal_)(int) = nullptr;
};

TEST_F(RecorderFiles, ANewFileThatCannotBeStartedIsRemovedNotLeftUnreadable) {
  std::optional<recorder::RecordingFiles> files;
  {
    const FileSizeLimit full_disk(4);
    files.emplace(options(dir_ / "out"), channels_, "x");
    write_messages(*files, 3);
    const recorder::RecordingStats s = files->stats();
    EXPECT_FALSE(s.writing);
    EXPECT_EQ(s.messages_dropped, 3U);
    gaitdds::test::expect_one_line_mentioning(s.last_error, "write failed");
    gaitdds::test::expect_one_line_mentioning(s.last_error, "removed it, retrying every 10 ms");
    EXPECT_TRUE(mcap_files(dir_ / "out").empty()) << "no empty or cut file is left";
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // room again, and the retry period is over
  files->tick();
  write_messages(*files, 2);
  EXPECT_TRUE(files->stats().writing) << files->stats().last_error;
  files->close();
  const auto written = mcap_files(dir_ / "out");
  ASSERT_EQ(written.size(), 1U);
  EXPECT_EQ(mcap::read_file(written[0]).messages.size(), 2U);
}

TEST_F(RecorderFiles, ConfigurationErrorsNameFileAndField) {
  const auto write_config = [&](const std::string& text) {
    std::ofstream(dir_ / "recorder.yaml") << "dds: {profiles_file: p.xml, domain_id: 3}\n" << text;
    return dir_ / "recorder.yaml";
  };
  const auto expect_error = [&](const std::string& text, const std::string& message) {
    try {
      (void)recorder::load_recorder_config(write_config(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::io::ConfigError& e) {
      gaitdds::test::expect_one_line_mentioning(e.what(), message);
    }
  };
  expect_error("files: {flush_period_ms: 500}\n", "recorder.yaml: files.flush_period_ms: must be in [1, 100]");
  expect_error("files: {rotate_mb: 0}\n", "files.rotate_mb: must be >= 0.01");
  expect_error("files: {file_prefix: a/b}\n", "files.file_prefix");
  expect_error("files: {outptu_dir: x}\n", "files.outptu_dir: unknown field");
  expect_error("streams_from: sample\n", "recorder.yaml: streams_from: must be bundles or samples, not 'sample'");
  const recorder::RecorderConfig ok = recorder::load_recorder_config(write_config("files: {output_dir: rec}\n"));
  EXPECT_EQ(ok.files.output_dir, dir_ / "rec") << "relative to the configuration file";
  EXPECT_EQ(ok.files.flush_period, std::chrono::milliseconds(50));
  EXPECT_EQ(ok.streams, service::StreamSource::kBundles);
  EXPECT_EQ(recorder::load_recorder_config(write_config("streams_from: samples\n")).streams,
            service::StreamSource::kSamples);
}

TEST(RecordedTopics, AreEveryGaitddsTopic) {
  const auto topics = recorder::recorded_topics();
  ASSERT_EQ(topics.size(), 7U);
  EXPECT_EQ(topics.front().topic, "gait/imu");
  EXPECT_EQ(topics.back().type_name, "gaitdds::msg::ServiceStatus");
}

}  // namespace
