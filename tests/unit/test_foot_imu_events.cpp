#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <vector>

#include "gaitdds/offline/formats/ipol.hpp"
#include "gaitdds/offline/labels/foot_imu_events.hpp"
#include "synthetic_foot.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

constexpr double kFootImuRateHz = 100.0;

using gaitdds::test::foot_rate;

TEST(FootImuEvents, FindsLiftoffAtTheHalfRiseAndTouchdownAtTheLevelCrossing) {
  std::vector<double> rate;
  for (int i = 0; i < 1200; ++i) {
    rate.push_back(foot_rate(i / kFootImuRateHz, 0.5));  // at rest at t = 0
  }
  labels::FootEventOptions o;
  o.liftoff_offset_s = 0.0;
  o.touchdown_offset_s = 0.0;
  const labels::FootEvents e = labels::detect_foot_events(rate, kFootImuRateHz, o);
  ASSERT_EQ(e.liftoff_s.size(), 11U);  // 0.5, 1.6 … 11.5 s
  ASSERT_EQ(e.touchdown_s.size(), 11U);
  for (std::size_t k = 0; k < e.liftoff_s.size(); ++k) {
    const double liftoff = 0.5 + 1.1 * static_cast<double>(k);
    // The dip's half-rise (−5 rad/s) is 25 ms before liftoff; −1 rad/s on the
    // linear fall from +6 to −4 is 70 ms after the fall starts, 0.37 s after liftoff.
    EXPECT_NEAR(e.liftoff_s[k], liftoff - 0.025, 0.002) << k;
    EXPECT_NEAR(e.touchdown_s[k], liftoff + 0.37, 0.002) << k;
  }
  o.liftoff_offset_s = 0.025;
  EXPECT_NEAR(labels::detect_foot_events(rate, kFootImuRateHz, o).liftoff_s.front(), 0.5, 0.002)
      << "offsets shift events";
}

TEST(FootImuEvents, StandingAndNaNAreHandled) {
  EXPECT_TRUE(labels::detect_foot_events(std::vector<double>(500, 0.01), kFootImuRateHz).liftoff_s.empty());
  std::vector<double> rate(100, 0.0);
  rate[50] = std::nan("");
  EXPECT_THROW((void)labels::detect_foot_events(rate, kFootImuRateHz), std::invalid_argument);
}

TEST(FootImuEvents, MatchingCountsMissedAndExtra) {
  const std::vector<double> reference{1.0, 2.0, 3.0, 4.0};
  const std::vector<double> detected{1.01, 2.3, 2.99, 4.0, 5.0};
  const labels::EventMatch m = labels::match_events(reference, detected, 0.15);
  EXPECT_EQ(m.errors_s.size(), 3U);
  EXPECT_EQ(m.missed, 1U);  // 2.0: the nearest detection is 0.3 s away
  EXPECT_EQ(m.extra, 2U);   // 2.3 and 5.0
  EXPECT_NEAR(m.errors_s[0], 0.01, 1e-12);
  EXPECT_EQ(m.missed_references, std::vector<std::size_t>{1});
  EXPECT_EQ(m.extra_detections, (std::vector<std::size_t>{1, 4}));
}

TEST(FootImuEvents, AFootThatLandsFlatTouchesDownWhereItsRateReachesZero) {
  // The last step of a walk: a push-off dip, a swing arch, and the foot comes
  // to rest with no heel-strike rebound below zero.
  std::vector<double> rate(300, 0.0);
  for (int i = 0; i < 10; ++i) {
    rate[static_cast<std::size_t>(90 + i)] = -2.0 * std::sin(std::numbers::pi * i / 10.0);  // 0.9–1.0 s
  }
  for (int i = 0; i <= 40; ++i) {  // 1.0–1.4 s: up to +3 rad/s, down to −0.2 at 1.4 s
    rate[static_cast<std::size_t>(100 + i)] = 3.0 * std::sin(std::numbers::pi * i / 40.0) - 0.2 * i / 40.0;
  }
  labels::FootEventOptions o;
  o.liftoff_offset_s = 0.0;
  o.flat_landing_offset_s = 0.0;
  const labels::FootEvents e = labels::detect_foot_events(rate, kFootImuRateHz, o);
  ASSERT_EQ(e.touchdown_s.size(), 1U);
  EXPECT_GT(e.touchdown_s[0], 1.38);
  EXPECT_LT(e.touchdown_s[0], 1.41);
}

class Ipol : public gaitdds::test::TempDirTest {};

TEST_F(Ipol, LostPacketsAreInterpolatedAndDuplicatesKeptOnce) {
  std::ofstream(dir_ / "1-1_lf.txt") << "Acquisition frequency: 100 Hz\n"
                                        "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\n"
                                        "1\t0\t0\t9.8\t0\t1\t0\t0\t0\t0\n"
                                        "2\t0\t0\t9.8\t0\t2\t0\t0\t0\t0\n"
                                        "2\t0\t0\t9.8\t0\t7\t0\t0\t0\t0\n"
                                        "5\t0\t0\t9.8\t0\t5\t0\t0\t0\t0\n";
  const formats::ipol::FootRecording r = formats::ipol::read_foot_file(dir_ / "1-1_lf.txt");
  ASSERT_EQ(r.gyro_radps.size(), 6U);  // packets 0 … 5
  EXPECT_DOUBLE_EQ(r.gyro_radps[0][1], 1.0) << "before the first packet: held";
  EXPECT_DOUBLE_EQ(r.gyro_radps[2][1], 2.0) << "the first of two packets 2";
  EXPECT_DOUBLE_EQ(r.gyro_radps[3][1], 3.0) << "lost packet 3: interpolated";
  EXPECT_DOUBLE_EQ(r.gyro_radps[4][1], 4.0);
  EXPECT_EQ(r.lost_packets, 2U);
  EXPECT_EQ(r.duplicate_packets, 1U);
}

TEST_F(Ipol, BadFilesNameFileLineAndField) {
  std::ofstream(dir_ / "a.txt") << "Acquisition frequency: fast\n";
  try {
    (void)formats::ipol::read_foot_file(dir_ / "a.txt");
    FAIL();
  } catch (const std::runtime_error& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "a.txt:1: expected 'Acquisition frequency");
  }
  std::ofstream(dir_ / "t.json") << R"({"Subject": 1, "Trial": 2, "TrialBoundaries": [1], "UTurnBoundaries": [3, 4],
                                     "LeftFootEvents": [], "RightFootEvents": []})";
  try {
    (void)formats::ipol::read_trial(dir_ / "t.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "t.json: TrialBoundaries: must be [start, end]");
  }
  std::ofstream(dir_ / "ok.json") << R"({"Subject": 3, "Trial": 2, "TrialBoundaries": [10, 900],
    "UTurnBoundaries": [400, 500], "LeftFootEvents": [[20, 60], [130, 170]], "RightFootEvents": [[75, 115]]})";
  const formats::ipol::Trial t = formats::ipol::read_trial(dir_ / "ok.json");
  EXPECT_EQ(t.subject, 3);
  EXPECT_EQ(t.walking.second, 900);
  ASSERT_EQ(t.left_steps.size(), 2U);
  EXPECT_EQ(t.left_steps[1].first, 130);
}

}  // namespace
