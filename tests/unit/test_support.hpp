#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../lib/plausible_calibration.hpp"
#include "gaitdds/core/io/calibration_file.hpp"

namespace gaitdds::test {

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
