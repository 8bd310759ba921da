// Bundles: every sample of a per-sample stream once more, a message per
// period, for the recorder; and a tap on them that hands each sample over as
// if it had come alone (docs/topics.md#bundles).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "dds_suite.hpp"
#include "gaitdds/service/bundle_writer.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/topic_tap.hpp"

using namespace gaitdds;
using namespace gaitdds::service;

namespace {

const TapProfiles kRecorderProfiles{profiles::kRecorderReader, profiles::kRecorderLatchedReader,
                                    profiles::kRecorderBatchReader};
constexpr std::size_t kImuChannel = 0;  // every_topic()'s first
constexpr auto kArrival = std::chrono::seconds(3);

// What a tap handed over on gait/imu's channel, in order.
class ImuTap {
 public:
  ImuTap(DdsSession& session, StreamSource streams)
      : tap_(session, kRecorderProfiles, streams, [this](const fdds::SampleInfo&, TappedSample s) { on_sample(s); }) {}

  struct Received {
    std::uint32_t seq = 0;
    std::int64_t older_than_message_ns = 0;
  };
  // The first `n` samples, once they have arrived (fewer after kArrival).
  std::vector<Received> wait_for(std::size_t n) {
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, kArrival, [&] { return received_.size() >= n; });
    return received_;
  }

 private:
  void on_sample(const TappedSample& sample) {
    msg::ImuSample imu;
    if (sample.channel != kImuChannel || !from_cdr<msg::ImuSamplePubSubType>(sample.cdr, imu)) {
      return;
    }
    std::lock_guard lock(mutex_);
    received_.push_back({imu.seq(), sample.older_than_message_ns});
    arrived_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Received> received_;
  EveryTopicTap tap_;  // last: its callbacks use the members above
};

msg::ImuSample imu_sample(std::uint32_t seq, std::int64_t host_time_ns) {
  msg::ImuSample sample;
  sample.device_id("bundled_shank");
  sample.seq(seq);
  sample.host_time_ns(host_time_ns);
  return sample;
}

// Whether `holds()` becomes true within `limit`, polled every 10 ms.
template <typename Condition>
bool within(std::chrono::seconds limit, Condition holds) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!holds() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return holds();
}

template <typename Counters>
bool matched_within(const Counters& counters, std::chrono::seconds limit) {
  return within(limit, [&] { return counters.matched_readers >= 1; });
}

class Bundles : public gaitdds::test::DdsSuite<91> {};

}  // namespace

TEST_F(Bundles, EverySampleArrivesOnceInOrderInAFewMessagesEachStampedAsIfItHadComeAlone) {
  ImuTap tap(*session_, StreamSource::kBundles);
  ImuBundleWriter writer(*session_, topics::kImuBundle);
  ASSERT_TRUE(matched_within(writer.counters(), std::chrono::seconds(5)));
  constexpr std::uint32_t kSamples = 60;  // 300 ms at 200 Hz: about six 50-ms bundles
  constexpr std::int64_t kSamplePeriodNs = 5'000'000;
  const std::int64_t start_ns = realtime_ns();
  for (std::uint32_t seq = 0; seq < kSamples; ++seq) {
    writer.add(imu_sample(seq, start_ns + seq * kSamplePeriodNs));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto received = tap.wait_for(kSamples);
  ASSERT_EQ(received.size(), kSamples);
  std::size_t newest_of_a_bundle = 0;
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    EXPECT_EQ(received[i].seq, i);
    // The host times are 5 ms apart: within a bundle, 0, 5, 10 ... ms older than its newest.
    EXPECT_EQ(received[i].older_than_message_ns % kSamplePeriodNs, 0) << i;
    EXPECT_LE(received[i].older_than_message_ns, 255 * kSamplePeriodNs) << i;
    if (received[i].older_than_message_ns == 0) {
      ++newest_of_a_bundle;
    }
  }
  // The flusher counts a bundle once its write returns, which can be after
  // the reader has it.
  EXPECT_TRUE(within(std::chrono::seconds(2), [&] { return writer.samples_written() == kSamples; }));
  EXPECT_EQ(newest_of_a_bundle, writer.counters().written.load()) << "one newest sample per bundle";
  EXPECT_LE(writer.counters().written.load(), kSamples / 4) << "a message per period, not per sample";
}

TEST_F(Bundles, AFullBundleLeavesAtOnceAndTheRestOnceTheStreamStops) {
  ImuTap tap(*session_, StreamSource::kBundles);
  ImuBundleWriter writer(*session_, topics::kImuBundle);
  ASSERT_TRUE(matched_within(writer.counters(), std::chrono::seconds(5)));
  const std::uint32_t samples = msg::SAMPLE_BATCH_MAX_SAMPLES + 44;
  for (std::uint32_t seq = 0; seq < samples; ++seq) {
    writer.add(imu_sample(seq, 0));
  }
  EXPECT_EQ(writer.counters().written.load(), 1U) << "the full bundle, written inside add()";
  const auto received = tap.wait_for(samples);
  ASSERT_EQ(received.size(), samples) << "the 44 left over come from the timer, with no further add()";
  // The timer counts its write once write() has returned: the tap may have the bundle first.
  EXPECT_TRUE(within(std::chrono::seconds(1), [&] { return writer.counters().written.load() == 2U; }))
      << "written " << writer.counters().written.load() << ", expected 2";
  EXPECT_EQ(received.back().seq, samples - 1);
}

TEST_F(Bundles, WhatIsCollectedLeavesWhenTheWriterGoes) {
  ImuTap tap(*session_, StreamSource::kBundles);
  {
    ImuBundleWriter writer(*session_, topics::kImuBundle, std::chrono::hours(1));
    ASSERT_TRUE(matched_within(writer.counters(), std::chrono::seconds(5)));
    for (std::uint32_t seq = 0; seq < 5; ++seq) {
      writer.add(imu_sample(seq, 0));
    }
    EXPECT_EQ(writer.counters().written.load(), 0U) << "an hour's period: nothing is due yet";
  }
  EXPECT_EQ(tap.wait_for(5).size(), 5U);
}

TEST_F(Bundles, ATapReadsEitherTheBundlesOrTheSamplesNeverBoth) {
  TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType> sample_writer(*session_, topics::kImu, profiles::kImuWriter);
  ImuBundleWriter bundle_writer(*session_, topics::kImuBundle);
  {
    ImuTap bundles(*session_, StreamSource::kBundles);
    ASSERT_TRUE(matched_within(bundle_writer.counters(), std::chrono::seconds(5)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(sample_writer.counters().matched_readers.load(), 0) << "the control path's writer does not send to it";
  }
  ImuTap samples(*session_, StreamSource::kSamples);
  ASSERT_TRUE(matched_within(sample_writer.counters(), std::chrono::seconds(5)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(bundle_writer.counters().matched_readers.load(), 0);
}
