#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "gaitdds/offline/import/hugadb_import.hpp"
#include "synthetic_foot.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
namespace hugadb = formats::hugadb;

int gyro_counts(double radps) {
  return static_cast<int>(std::lround(radps * 180.0 / std::numbers::pi / hugadb::kGyroDegPerSecondPerCount));
}

// What a HuGaDB file of the right leg would hold: `standing_s` of standing,
// then `walking_s` of level walking with the synthetic foot rate (strides of
// 1.1 s, liftoff at 63.6 %). The foot sensor sits at 45° between its y and z
// axes with the opposite sign; the shank swings with the foot.
struct SyntheticFile {
  double standing_s = 2.0;
  double walking_s = 40.0;
  double acc_saturated_fraction = 0.0;  // of the walking samples, on the shank's acc_x
  bool foot_amplified = false;          // ×10: the foot gyroscope clips
};

std::string hugadb_text(const SyntheticFile& f) {
  std::string text =
      "#Activity\twalking\n#ActivityID\t1\n#Date 10-26-17-47\n"
      "acc_rf_x\tacc_rf_y\tacc_rf_z\tgyro_rf_x\tgyro_rf_y\tgyro_rf_z\t"
      "acc_rs_x\tacc_rs_y\tacc_rs_z\tgyro_rs_x\tgyro_rs_y\tgyro_rs_z\tact\n";
  const auto standing = static_cast<int>(f.standing_s * hugadb::kSampleRateHz);
  const auto total = standing + static_cast<int>(f.walking_s * hugadb::kSampleRateHz);
  int saturated = 0;
  for (int i = 0; i < total; ++i) {
    const double t = i / hugadb::kSampleRateHz;
    const bool walking = i >= standing;
    const double rate = walking ? gaitdds::test::foot_rate(t - f.standing_s, 0.5) : 0.0;
    const double gain = f.foot_amplified ? 10.0 : 1.0;
    const auto clip = [](double counts) { return static_cast<int>(std::clamp(counts, -32768.0, 32767.0)); };
    const int foot_y = clip(-gain * gyro_counts(rate * std::numbers::sqrt2 / 2.0));
    // −1 g: x down the shank, ±0.12 g of stride rhythm while walking.
    int acc_x = walking ? -16384 + static_cast<int>(2000.0 * std::sin(2.0 * std::numbers::pi * t / 1.1)) : -16384;
    if (walking && saturated < f.acc_saturated_fraction * (i - standing + 1)) {
      acc_x = -32768;
      ++saturated;
    }
    text += "0\t0\t16384\t0\t" + std::to_string(foot_y) + "\t" + std::to_string(foot_y) + "\t" + std::to_string(acc_x) +
            "\t0\t0\t0\t" + std::to_string(-gyro_counts(0.8 * rate)) + "\t0\t" + (walking ? "1" : "8") + "\n";
  }
  return text;
}

class HugadbImport : public gaitdds::test::TempDirTest {
 protected:
  import::HugadbImport run(const SyntheticFile& f, const hugadb::CorruptionList& corrupt = {}) {
    const auto path = dir_ / "HuGaDB_v1_walking_04_02.txt";
  std::ofstream(path) << hugadb_text(f);
  return import::import_hugadb(hugadb::read_file(path), "right", corrupt);
}
};  // namespace

TEST_F(HugadbImport, ResamplesTo200HzAndLabelsPhaseFromTheFootImu) {
  const import::HugadbImport result = run({});
  ASSERT_TRUE(result.recording) << result.excluded_because;
  EXPECT_EQ(result.phase_note, "");
  const formats::Recording& r = *result.recording;
  EXPECT_EQ(r.metadata.sample_rate_hz, 200.0);
  EXPECT_EQ(r.metadata.subject, "hugadb-04");
  EXPECT_EQ(r.metadata.side, "right");
  EXPECT_NEAR(r.time_s.back(), 42.0, 0.05);
  EXPECT_NEAR(r.acc_mps2[100][1], 9.81, 1e-3) << "shank frame: gravity along +proximal";
  EXPECT_EQ(r.mode[100], formats::ModeLabel::NotWalking);
  EXPECT_TRUE(std::isnan(r.slope_deg[100]));
  EXPECT_EQ(r.mode[1000], formats::ModeLabel::LevelWalking);
  EXPECT_EQ(r.slope_deg[1000], 0.0);

  // 36 strides of 1.1 s in 40 s of walking; the first and the last are incomplete.
  EXPECT_GE(result.strides.strides_kept, 33U);
  EXPECT_LE(result.strides.strides_kept, 36U);
  // Swing 0.4 s of 1.1: the detector's offsets (−10 ms, +15 ms) and its level
  // crossing (37 ms before the modelled heel strike) put liftoff at 62 %.
  EXPECT_NEAR(result.median_stance_percent[0], 61.8, 1.5);
  EXPECT_TRUE(std::isnan(result.median_stance_percent[1]));
  // Phase restarts at each touchdown, which lies 0.4 s after a liftoff at 2.5 + 1.1 k s.
  const auto touchdown = static_cast<std::size_t>(std::lround((2.0 + 0.5 + 1.1 * 10 + 0.4) * 200.0));
  double lowest = 100.0;
  for (std::size_t i = touchdown - 10; i < touchdown + 10; ++i) {
    lowest = std::min(lowest, r.phase_percent[i]);
  }
  EXPECT_LT(lowest, 1.0);
}

TEST_F(HugadbImport, ExcludesCorruptedAndSaturatedShanksAndSaysWhy) {
  const hugadb::CorruptionList listed{{"HuGaDB_v1_walking_04_02.txt", {"right_shank"}}};
  import::HugadbImport result = run({}, listed);
  EXPECT_FALSE(result.recording);
  EXPECT_EQ(result.excluded_because, "corrupted_gyro.tsv lists the right_shank gyroscope");

  SyntheticFile saturated;
  saturated.acc_saturated_fraction = 0.2;
  result = run(saturated);
  EXPECT_FALSE(result.recording);
  gaitdds::test::expect_one_line_mentioning(result.excluded_because,
                                            "shank accelerometer saturated (2 g): 20.0 % of the walking samples");

  SyntheticFile standing_only;
  standing_only.walking_s = 0.0;
  EXPECT_EQ(run(standing_only).excluded_because, "no walking, stair ascent or descent");

  SyntheticFile short_walk;
  short_walk.walking_s = 4.0;
  result = run(short_walk);
  EXPECT_FALSE(result.recording);
  gaitdds::test::expect_one_line_mentioning(result.excluded_because, "too little level walking for the normalisation");
}

TEST_F(HugadbImport, AnAmplifiedFootGyroscopeLeavesModeLabelsButNoPhase) {
  SyntheticFile amplified;
  amplified.foot_amplified = true;
  import::HugadbImport result = run(amplified);
  ASSERT_TRUE(result.recording);
  EXPECT_GT(result.foot_gyro_clipped_fraction, 0.005);
  gaitdds::test::expect_one_line_mentioning(result.phase_note, "foot gyroscope at full scale");
  for (const double phase : result.recording->phase_percent) {
    ASSERT_TRUE(std::isnan(phase));
  }
  EXPECT_EQ(result.recording->mode.back(), formats::ModeLabel::LevelWalking);

  const hugadb::CorruptionList listed{{"HuGaDB_v1_walking_04_02.txt", {"right_foot"}}};
  result = run({}, listed);
  ASSERT_TRUE(result.recording);
  EXPECT_EQ(result.phase_note, "corrupted_gyro.tsv lists the right_foot gyroscope");
}

}  // namespace
