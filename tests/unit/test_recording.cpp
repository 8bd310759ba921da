#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "gaitdds/offline/formats/recording.hpp"
#include "test_support.hpp"

using namespace gaitdds::core;
using namespace gaitdds::offline;
using namespace gaitdds::offline::formats;
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Recording sample_recording(bool with_contact) {
  Recording r;
  r.metadata = {"left_shank", "left", "S07", 200.0, "unit test", signal::MountingConfig::from_text("-x", "+y", "-z")};
  for (int i = 0; i < 5; ++i) {
    r.time_s.push_back(0.005 * i);
    r.acc_mps2.push_back({0.1 * i, 9.81 + i, -0.2});
    r.gyro_radps.push_back({0.01, -0.02, 3.25 * i});
    r.phase_percent.push_back(i == 2 ? kNaN : 12.5 * i);
    r.slope_deg.push_back(i < 3 ? 0.0 : 26.0);
    r.mode.push_back(i < 3 ? ModeLabel::LevelWalking : (i == 3 ? ModeLabel::StairAscent : ModeLabel::Unlabelled));
    if (with_contact) {
      r.heel_force.push_back(100.0 * i);
      r.ball_force.push_back(0.5);
      r.toe_force.push_back(i == 4 ? kNaN : 0.0);
    }
  }
  return r;
}

class RecordingTest : public gaitdds::test::TempDirTest {
 protected:
  // A CSV with the given text and a valid metadata file beside it.
  fs::path csv_with(const std::string& text) const {
    const fs::path csv = dir_ / "r.csv";
    write_recording(sample_recording(false), csv);
    std::ofstream(csv) << text;
    return csv;
  }
  std::string error_reading(const fs::path& csv) const {
    try {
      (void)read_recording(csv);
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "read";
  }
};

const std::string kHeader =
    "time_s,acc_anterior_mps2,acc_proximal_mps2,acc_right_mps2,gyro_anterior_radps,gyro_proximal_radps,"
    "gyro_right_radps,phase_percent,slope_deg,mode\n";

const auto expect_error = gaitdds::test::expect_one_line_mentioning;

}  // namespace

TEST_F(RecordingTest, RoundTripIsExactIncludingUnknownLabels) {
  for (const bool contact : {false, true}) {
    const Recording original = sample_recording(contact);
    const fs::path csv = dir_ / "walk.csv";
    write_recording(original, csv);
    EXPECT_TRUE(fs::exists(dir_ / "walk.yaml"));
    const Recording back = read_recording(csv);
    EXPECT_EQ(back.metadata.device_id, "left_shank");
    EXPECT_EQ(back.metadata.side, "left");
    EXPECT_EQ(back.metadata.subject, "S07");
    EXPECT_EQ(back.metadata.mounting.describe(), original.metadata.mounting.describe());
    EXPECT_EQ(back.time_s, original.time_s);
    EXPECT_EQ(back.acc_mps2, original.acc_mps2);
    EXPECT_EQ(back.gyro_radps, original.gyro_radps);
    EXPECT_EQ(back.mode, original.mode);
    EXPECT_EQ(back.slope_deg, original.slope_deg);
    EXPECT_TRUE(std::isnan(back.phase_percent[2]));
    EXPECT_EQ(back.phase_percent[3], 37.5);
    EXPECT_EQ(back.has_contact(), contact);
    if (contact) {
      EXPECT_EQ(back.heel_force[4], 400.0);
      EXPECT_TRUE(std::isnan(back.toe_force[4]));
    }
    EXPECT_TRUE(back.ignored_columns.empty());
  }
}

TEST_F(RecordingTest, ButtonPressesRoundTrip) {
  Recording original = sample_recording(true);
  original.button.assign(original.size(), ModeLabel::Unlabelled);
  original.button[3] = ModeLabel::StairAscent;
  write_recording(original, dir_ / "b.csv");
  const Recording back = read_recording(dir_ / "b.csv");
  EXPECT_EQ(back.button, original.button);
  const Recording without = read_recording(csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0,LW\n"));
  EXPECT_TRUE(without.button.empty());
}

TEST_F(RecordingTest, SagittalChannelsComeFromTheShankFrame) {
  const auto samples = sample_recording(false).sagittal();
  EXPECT_EQ(samples[1].acc_long_mps2, 10.81);
  EXPECT_EQ(samples[1].acc_ap_mps2, 0.1);
  EXPECT_EQ(samples[1].gyro_ml_radps, 3.25);
}

TEST_F(RecordingTest, LabelColumnsAreOptionalAndUnknownColumnsAreReported) {
  const fs::path csv = csv_with(
      "time_s,acc_anterior_mps2,acc_proximal_mps2,acc_right_mps2,gyro_anterior_radps,gyro_proximal_radps,"
      "gyro_right_radps,temperature_c\n0,0,9.8,0,0,0,1,21.5\n0.005,0,9.8,0,0,0,1,21.5\n");
  const Recording r = read_recording(csv);
  EXPECT_EQ(r.size(), 2U);
  EXPECT_TRUE(std::isnan(r.phase_percent[0]));
  EXPECT_EQ(r.mode[1], ModeLabel::Unlabelled);
  EXPECT_EQ(r.ignored_columns, std::vector<std::string>{"temperature_c"});
}

TEST_F(RecordingTest, MissingColumnNamesFileLineAndColumn) {
  const std::string message = error_reading(csv_with("time_s,acc_anterior_mps2\n0,1\n"));
  expect_error(message, "r.csv:1: missing column acc_proximal_mps2");
}

TEST_F(RecordingTest, NonNumericValueNamesLineAndColumn) {
  const std::string message = error_reading(csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0,LW\n0.005,0,abc,0,0,0,1,0,0,LW\n"));
  expect_error(message, "r.csv:3:3 (acc_proximal_mps2): 'abc' is not a number");
}

TEST_F(RecordingTest, NonMonotonicTimeNamesTheLine) {
  const std::string message = error_reading(
      csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0,LW\n0.01,0,9.8,0,0,0,1,0,0,LW\n0.005,0,9.8,0,0,0,1,0,0,LW\n"));
  expect_error(message, "r.csv:4:1 (time_s): 0.005 does not increase");
}

TEST_F(RecordingTest, MissingTimeIsAnError) {
  expect_error(error_reading(csv_with(kHeader + ",0,9.8,0,0,0,1,0,0,LW\n")), "r.csv:2:1 (time_s): '' is not a number");
}

TEST_F(RecordingTest, WrongFieldCountAndBadModeAreNamed) {
  expect_error(error_reading(csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0\n")), "r.csv:2: 9 fields, the header has 10");
  expect_error(error_reading(csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0,walk\n")),
               "r.csv:2:10 (mode): 'walk' is not LW, SA, SD, NW or empty");
}

TEST_F(RecordingTest, DuplicateColumnAndEmptyFile) {
  expect_error(error_reading(csv_with("time_s,time_s\n")), "r.csv:1:2: column time_s appears twice");
  expect_error(error_reading(csv_with("")), "r.csv:1: empty file");
  expect_error(error_reading(csv_with(kHeader)), "no samples");
}

TEST_F(RecordingTest, MissingOrBadMetadataIsNamed) {
  const fs::path csv = csv_with(kHeader + "0,0,9.8,0,0,0,1,0,0,LW\n");
  std::ofstream(dir_ / "r.yaml") << "format: gaitdds-recording\nformat_version: 1\nsample_rate_hz: 200\n";
  expect_error(error_reading(csv), "r.yaml: device_id: missing");
  std::ofstream(dir_ / "r.yaml")
      << "format: gaitdds-recording\nformat_version: 1\nsample_rate_hz: 200\n"
         "device_id: a\nside: up\nsubject: s\nmounting: {anterior: +x, proximal: +y, right: +z}\n";
  expect_error(error_reading(csv), "r.yaml: side: must be left or right");
  std::ofstream(dir_ / "r.yaml")
      << "format: gaitdds-recording\nformat_version: 1\nsample_rate_hz: 200\n"
         "device_id: a\nside: left\nsubject: s\nmounting: {anterior: +x, proximal: +y, right: -z}\n";
  expect_error(error_reading(csv), "r.yaml: mounting: ");
  fs::remove(dir_ / "r.yaml");
  expect_error(error_reading(csv), "r.yaml: cannot open recording metadata");
  fs::remove(csv);
  expect_error(error_reading(csv), "r.csv: recording not found");
}
