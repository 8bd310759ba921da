#include <gtest/gtest.h>

#include <fstream>

#include "gaitdds/core/io/calibration_file.hpp"
#include "test_support.hpp"

using namespace gaitdds::core;
using gaitdds::test::expect_one_line_mentioning;

namespace {

class CalibrationFileTest : public gaitdds::test::TempDirTest {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto path = dir_ / "calibration.yaml";
    std::ofstream(path) << text;
    return path;
  }
  static io::CalibrationSet example() {
    io::CalibrationSet set;
    io::DeviceCalibration left;
    left.stats.mean = {11.8, -0.37, -0.03, 11.9, -0.36, -0.0018};
    left.stats.std = {9.7, 10.4, 2.85, 2.08, 2.04, 1.0 / 3.0};
    left.stats.samples_used = 4000;
    left.source = "online";
    left.computed_unix_ns = 1797161473571179461;
    set.devices["left_shank"] = left;
    return set;
  }
  std::string error_of(const std::string& text) {
    try {
      (void)io::load_calibration_file(write(text));
    } catch (const io::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
};

constexpr const char* kCalibrationFileHeader =
    "format: gaitdds-calibration-1\n"
    "features: {sample_rate_hz: 200, lowpass_cutoff_hz: 12, angle_time_constant_s: 1, velocity_time_constant_s: "
    "0.33333333333333331}\n";

}  // namespace

TEST_F(CalibrationFileTest, RoundTripsExactly) {
  const auto path = dir_ / "saved.yaml";
  io::save_calibration_file(example(), path);
  const io::CalibrationSet loaded = io::load_calibration_file(path);
  ASSERT_EQ(loaded.devices.size(), 1U);
  const auto& d = loaded.devices.at("left_shank");
  EXPECT_EQ(d.stats.mean, example().devices.at("left_shank").stats.mean);
  EXPECT_EQ(d.stats.std, example().devices.at("left_shank").stats.std);
  EXPECT_EQ(d.stats.samples_used, 4000U);
  EXPECT_EQ(d.source, "online");
  EXPECT_EQ(d.computed_unix_ns, 1797161473571179461);
  EXPECT_EQ(loaded.features, signal::FeatureConfig{});
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

TEST_F(CalibrationFileTest, BadFilesAreOneLineErrorsNamingTheField) {
  const std::string device = "devices:\n  - device_id: left\n    samples_used: 10\n";
  expect_one_line_mentioning(error_of(std::string(kCalibrationFileHeader) + device +
                                      "    feature_mean: [1, 2, 3]\n    feature_std: [1, 1, 1, 1, 1, 1]\n"),
                             "devices[0].feature_mean: needs 6 values, got 3");
  expect_one_line_mentioning(error_of(std::string(kCalibrationFileHeader) + device +
                                      "    feature_mean: [1, 2, 3, 4, 5, 6]\n    feature_std: [1, 1, 0, 1, 1, 1]\n"),
                             "devices[0].feature_std");
  expect_one_line_mentioning(error_of(std::string(kCalibrationFileHeader) + device +
                                      "    feature_mean: [1, 2, 3, 4, 5, x]\n    feature_std: [1, 1, 1, 1, 1, 1]\n"),
                             "devices[0].feature_mean: has the wrong type");
  expect_one_line_mentioning(error_of("format: gaitdds-calibration-1\n"), "features: missing");
  expect_one_line_mentioning(error_of("format: other\n"), "format: must be gaitdds-calibration-1");
  expect_one_line_mentioning(error_of(std::string(kCalibrationFileHeader) + "devices: []\n"),
                             "devices: must be a non-empty list");
  expect_one_line_mentioning(error_of("format: [unclosed\n"), "not valid YAML");
  expect_one_line_mentioning(error_of(std::string(kCalibrationFileHeader) + "colour: blue\n"), "colour: unknown field");
}

TEST_F(CalibrationFileTest, AFileForOtherFiltersIsRejectedAgainstTheModel) {
  io::CalibrationSet set = example();
  set.features.lowpass_cutoff_hz = 10.0;
  const auto path = dir_ / "other.yaml";
  io::save_calibration_file(set, path);
  try {
    io::check_calibration_matches(io::load_calibration_file(path), signal::FeatureConfig{}, path);
    FAIL() << "no error";
  } catch (const io::ConfigError& e) {
    expect_one_line_mentioning(e.what(), "features.lowpass_cutoff_hz");
  }
}
