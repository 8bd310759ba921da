#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/mcap.hpp"
#include "test_support.hpp"

namespace {

namespace mcap = gaitdds::offline::formats::mcap;

// The message of the McapError `write` throws, "" if it throws none.
std::string error_of(const std::function<void()>& write) {
  try {
    write();
  } catch (const mcap::McapError& e) {
    return e.what();
  }
  return "";
}

class Mcap : public gaitdds::test::TempDirTest {
 protected:
  // Two channels on one schema, n messages alternating between them.
  std::filesystem::path write_file(int n, bool close = true) {
    const auto path = dir_ / "r.mcap";
    EXPECT_NO_THROW(writer_.open(path, "gaitdds test"));
    EXPECT_NO_THROW(writer_.add_schema({1, "gaitdds::msg::ImuSample", "omgidl", "module gaitdds { };"}));
    EXPECT_NO_THROW(writer_.add_channel({1, 1, "gait/imu", "cdr", {{"device", "left_shank"}}}));
    EXPECT_NO_THROW(writer_.add_channel({2, 1, "gait/imu_copy", "cdr", {}}));
    for (int i = 0; i < n; ++i) {
      const auto byte = static_cast<std::uint8_t>(i);
      EXPECT_NO_THROW(writer_.write({static_cast<std::uint16_t>(1 + i % 2),
                                     static_cast<std::uint32_t>(i),
                                     1000u + static_cast<std::uint64_t>(i),
                                     900u + static_cast<std::uint64_t>(i),
                                     {byte, 0x00, 0x01, byte}}));
    }
    EXPECT_NO_THROW(close ? writer_.close() : writer_.flush());
    return path;
  }

  mcap::Writer writer_;
};

std::vector<char> bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(Mcap, RoundTripsSchemasChannelsAndMessages) {
  const auto path = write_file(10);
  const mcap::Contents c = mcap::read_file(path);
  EXPECT_TRUE(c.complete) << c.truncation;
  ASSERT_EQ(c.schemas.size(), 1U);
  EXPECT_EQ(c.schemas.at(1).name, "gaitdds::msg::ImuSample");
  EXPECT_EQ(c.schemas.at(1).data, "module gaitdds { };");
  ASSERT_EQ(c.channels.size(), 2U);
  EXPECT_EQ(c.channels.at(1).metadata.at("device"), "left_shank");
  ASSERT_EQ(c.messages.size(), 10U);
  EXPECT_EQ(c.messages[7].channel_id, 2);
  EXPECT_EQ(c.messages[7].sequence, 7U);
  EXPECT_EQ(c.messages[7].log_time_ns, 1007U);
  EXPECT_EQ(c.messages[7].publish_time_ns, 907U);
  EXPECT_EQ(c.messages[7].data, (std::vector<std::uint8_t>{7, 0, 1, 7}));
  EXPECT_EQ(writer_.messages_written(), 10U);
}

TEST_F(Mcap, ACutFileYieldsEveryWholeMessageBeforeTheCut) {
  const auto path = write_file(20, false);  // flushed, never closed: as after SIGKILL
  const std::vector<char> full = bytes_of(path);
  const mcap::Contents unclosed = mcap::read_file(path);
  EXPECT_FALSE(unclosed.complete);
  EXPECT_EQ(unclosed.messages.size(), 20U);
  std::size_t previous = 0;
  for (std::size_t cut = 8; cut <= full.size(); ++cut) {
    std::ofstream(dir_ / "cut.mcap", std::ios::binary).write(full.data(), static_cast<std::streamsize>(cut));
    const mcap::Contents c = mcap::read_file(dir_ / "cut.mcap");
    EXPECT_FALSE(c.complete);
    EXPECT_FALSE(c.truncation.empty());
    EXPECT_GE(c.messages.size(), previous) << "cut at " << cut;
    previous = c.messages.size();
  }
  EXPECT_EQ(previous, 20U);
}

TEST_F(Mcap, EachFlushIsAChunkAndACorruptChunkIsNamed) {
  const auto path = dir_ / "chunks.mcap";
  ASSERT_NO_THROW(writer_.open(path, "t"));
  ASSERT_NO_THROW(writer_.add_schema({1, "s", "omgidl", "x"}));
  ASSERT_NO_THROW(writer_.add_channel({1, 1, "a", "cdr", {}}));
  for (std::uint32_t i = 0; i < 30; ++i) {
    ASSERT_NO_THROW(writer_.write({1, i, 100u + i, 100u + i, {0xAB, 0xCD}}));
    if (i % 10 == 9) {
      ASSERT_NO_THROW(writer_.flush());
    }
  }
  ASSERT_NO_THROW(writer_.close());
  const mcap::Contents c = mcap::read_file(path);
  EXPECT_TRUE(c.complete);
  ASSERT_EQ(c.messages.size(), 30U);
  EXPECT_EQ(c.messages[29].sequence, 29U);

  std::vector<char> bytes = bytes_of(path);
  const std::string marker("\xAB\xCD");
  const auto at = std::search(bytes.begin(), bytes.end(), marker.begin(), marker.end());
  ASSERT_NE(at, bytes.end());
  *at = 0x00;
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    (void)mcap::read_file(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "chunks.mcap: chunk at byte");
    gaitdds::test::expect_one_line_mentioning(e.what(), "CRC mismatch");
  }
}

TEST_F(Mcap, NotMcapAndUnwritableAreOneLineNamingTheFile) {
  std::ofstream(dir_ / "x.mcap") << "hello, world";
  try {
    (void)mcap::read_file(dir_ / "x.mcap");
    FAIL();
  } catch (const std::runtime_error& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "x.mcap: not an MCAP file (bad magic)");
  }
  mcap::Writer w;
  gaitdds::test::expect_one_line_mentioning(error_of([&] { w.open(dir_ / "no" / "such" / "dir.mcap", "t"); }),
                                            "dir.mcap: cannot create recording: No such file or directory");
  EXPECT_FALSE(w.is_open());
}

TEST_F(Mcap, DiskFullIsAnErrorNotACrash) {
  mcap::Writer w;
  ASSERT_NO_THROW(w.open("/dev/full", "t"));  // every write to /dev/full fails with ENOSPC
  const std::string error = error_of([&] {
    w.add_schema({1, "s", "omgidl", std::string(10000, 'x')});
    w.flush();
  });
  gaitdds::test::expect_one_line_mentioning(error, "/dev/full: write failed: No space left on device");
  EXPECT_FALSE(w.is_open());
  EXPECT_EQ(error_of([&] { w.write({1, 0, 0, 0, {1}}); }), error) << "later calls report the same error";
}

}  // namespace
