#include <gtest/gtest.h>

#include "gaitdds/sensor_bridge/estimate_writers.hpp"

using namespace gaitdds::sensor_bridge;
using Sample = EstimateWriters::Sample;

namespace {

WriterId writer(std::uint8_t n) {
  WriterId id{};
  id[0] = n;
  return id;
}

const WriterId kEstimator = writer(1);
const WriterId kForger = writer(2);
const WriterId kRestarted = writer(3);

}  // namespace

TEST(EstimateWriters, TheFirstWriterOfADeviceIsFollowed) {
  EstimateWriters writers;
  EXPECT_FALSE(writers.followed_alive("right"));
  writers.matched(kEstimator);
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kAdopted);
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kFollowed);
  EXPECT_TRUE(writers.followed_alive("right"));
  EXPECT_FALSE(writers.intruded("right"));
}

TEST(EstimateWriters, ASecondWriterForTheSameDeviceIsAnAlarmUntilItIsGone) {
  EstimateWriters writers;
  writers.matched(kEstimator);
  writers.matched(kForger);
  ASSERT_EQ(writers.on_sample("right", kEstimator), Sample::kAdopted);
  EXPECT_EQ(writers.on_sample("right", kForger), Sample::kIntruder);
  EXPECT_TRUE(writers.intruded("right"));
  EXPECT_FALSE(writers.intruded("left"));  // per device
  EXPECT_EQ(writers.intruder_samples(), 1U);
  writers.liveliness_lost(kForger);
  EXPECT_FALSE(writers.intruded("right"));  // only while it is alive
  writers.liveliness_regained(kForger);
  EXPECT_TRUE(writers.intruded("right"));
  writers.unmatched(kForger);
  EXPECT_FALSE(writers.intruded("right"));
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kFollowed);
}

TEST(EstimateWriters, ASuccessorIsAdoptedOnlyOnceTheFollowedWriterIsGone) {
  EstimateWriters writers;
  writers.matched(kEstimator);
  writers.matched(kRestarted);
  ASSERT_EQ(writers.on_sample("right", kEstimator), Sample::kAdopted);
  EXPECT_EQ(writers.on_sample("right", kRestarted), Sample::kIntruder);  // both alive: an alarm
  writers.liveliness_lost(kEstimator);                                   // killed
  EXPECT_FALSE(writers.followed_alive("right"));
  EXPECT_FALSE(writers.intruded("right"));
  EXPECT_EQ(writers.on_sample("right", kRestarted), Sample::kAdopted);
  EXPECT_TRUE(writers.followed_alive("right"));
  EXPECT_FALSE(writers.intruded("right"));
  // The old one coming back is now the second writer.
  writers.liveliness_regained(kEstimator);
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kIntruder);
  EXPECT_TRUE(writers.intruded("right"));
}

TEST(EstimateWriters, AWriterThatIsNotMatchedIsNotAlive) {
  EstimateWriters writers;
  ASSERT_EQ(writers.on_sample("right", kEstimator), Sample::kAdopted);  // data before the match event
  EXPECT_FALSE(writers.followed_alive("right"));
  writers.matched(kEstimator);
  EXPECT_TRUE(writers.followed_alive("right"));
}

TEST(EstimateWriters, ASampleOfAWriterReportedLostShowsItIsAlive) {
  EstimateWriters writers;
  writers.matched(kEstimator);
  ASSERT_EQ(writers.on_sample("right", kEstimator), Sample::kAdopted);
  // Lost and regained reported in the other order: "lost" is the last word.
  writers.liveliness_regained(kEstimator);
  writers.liveliness_lost(kEstimator);
  EXPECT_FALSE(writers.followed_alive("right"));
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kRevived);
  EXPECT_TRUE(writers.followed_alive("right"));
  EXPECT_EQ(writers.on_sample("right", kEstimator), Sample::kFollowed);
  // A second writer that publishes is alive too, whatever its last liveliness report said.
  writers.matched(kForger);
  writers.liveliness_lost(kForger);
  EXPECT_EQ(writers.on_sample("right", kForger), Sample::kIntruder);
  EXPECT_TRUE(writers.intruded("right"));
  // Only matched writers: a sample does not stand in for discovery.
  writers.unmatched(kEstimator);
  EXPECT_EQ(writers.on_sample("left", kEstimator), Sample::kAdopted);
  EXPECT_FALSE(writers.followed_alive("left"));
}
