#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gaitdds/core/io/calibration_file.hpp"

namespace gaitdds::test {

// A plausible normalisation of one device (a shank at rest reads 9.81 m/s²
// along its long axis), as an online calibration would store it.
inline core::io::DeviceCalibration plausible_device_calibration() {
  core::io::DeviceCalibration c;
  c.stats.mean = {9.81, 0.0, 0.0, 9.81, 0.0, 0.0};
  c.stats.std = {3.0, 2.0, 2.5, 0.5, 0.4, 0.3};
  c.stats.samples_used = 1000;
  c.source = "online";
  return c;
}

// A fixture with a fresh folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("gaitdds-" + std::string(info->test_suite_name()) + "-" + std::string(info->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
};

// Errors at the edges are one line that names what is wrong.
inline void expect_one_line_mentioning(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nmissing: " << part;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
}

}  // namespace gaitdds::test
