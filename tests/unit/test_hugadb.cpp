#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "gaitdds/offline/formats/hugadb.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
namespace hugadb = formats::hugadb;

class Hugadb : public gaitdds::test::TempDirTest {
 protected:
  // A file with HuGaDB's three comment lines and the columns one shank needs.
  std::filesystem::path write_file(const std::string& name, const std::string& rows) {
    const auto path = dir_ / name;
    std::ofstream out(path);
    out << "#Activity\twalking\n#ActivityID\t1\n#Date 10-26-17-47\n"
        << "acc_rs_x\tacc_rs_y\tacc_rs_z\tgyro_rs_x\tgyro_rs_y\tgyro_rs_z\tact\n"
        << rows;
    return path;
  }
};

TEST_F(Hugadb, MapsTheShankSensorOntoTheShankFrameInSIUnits) {
  // Standing: acc_x = −1 g (x points down the shank); swing: gyro_y negative.
  const auto path =
      write_file("HuGaDB_v1_walking_06_03.txt", "-16384\t0\t0\t0\t0\t0\t8\n0\t0\t8192\t0\t-16384\t0\t1\n");
  const hugadb::File file = hugadb::read_file(path);
  ASSERT_EQ(file.size(), 2U);
  const hugadb::ShankData shank = hugadb::shank_data(file, "right");
  EXPECT_NEAR(shank.acc_mps2[0][1], 9.81, 1e-9);  // proximal
  EXPECT_NEAR(shank.acc_mps2[0][0], 0.0, 1e-12);
  EXPECT_NEAR(shank.acc_mps2[1][0], 0.5 * 9.81, 1e-9);                           // sensor z is anterior
  EXPECT_NEAR(shank.gyro_radps[1][2], 1000.0 * std::numbers::pi / 180.0, 1e-9);  // forward swing > 0
  EXPECT_EQ(shank.activity[0], hugadb::Activity::Standing);
  EXPECT_EQ(hugadb::mode_of(shank.activity[1]), formats::ModeLabel::LevelWalking);
  EXPECT_EQ(hugadb::mode_of(hugadb::Activity::GoingDown), formats::ModeLabel::StairDescent);
  EXPECT_EQ(hugadb::mode_of(hugadb::Activity::Bicycling), formats::ModeLabel::NotWalking);
  EXPECT_DOUBLE_EQ(shank.gyro_clipped_fraction, 0.0);
  EXPECT_EQ(hugadb::subject_of(path), 6);
  EXPECT_EQ(hugadb::subject_of("notes.txt"), -1);
}

TEST_F(Hugadb, CountsGyroscopeSamplesAtFullScale) {
  const auto path = write_file(
      "f.txt", "0\t0\t0\t0\t-32768\t0\t1\n0\t0\t0\t0\t100\t0\t1\n0\t0\t0\t32767\t0\t0\t1\n0\t0\t0\t0\t0\t0\t1\n");
  EXPECT_DOUBLE_EQ(hugadb::shank_data(hugadb::read_file(path), "right").gyro_clipped_fraction, 0.5);
}

TEST_F(Hugadb, BadFilesNameFileLineAndColumn) {
  const auto bad_number = write_file("a.txt", "1\t2\t3\t4\tx5\t6\t1\n");
  try {
    (void)hugadb::read_file(bad_number);
    FAIL();
  } catch (const formats::RecordingError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "a.txt:5:5 (gyro_rs_y): 'x5' is not an integer");
  }
  const auto short_row = write_file("b.txt", "1\t2\t3\n");
  EXPECT_THROW((void)hugadb::read_file(short_row), formats::RecordingError);
  const auto bad_activity = write_file("c.txt", "0\t0\t0\t0\t0\t0\t13\n");
  try {
    (void)hugadb::shank_data(hugadb::read_file(bad_activity), "right");
    FAIL();
  } catch (const formats::RecordingError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "act: 13 at sample 0");
  }
  try {
    (void)hugadb::shank_data(hugadb::read_file(bad_activity), "left");
    FAIL();
  } catch (const formats::RecordingError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "missing column acc_ls_x");
  }
  EXPECT_THROW((void)hugadb::read_file(dir_ / "absent.txt"), formats::RecordingError);
}

TEST_F(Hugadb, ReadsTheCorruptedGyroscopeList) {
  const auto path = dir_ / "corrupted_gyro.tsv";
  std::ofstream(path) << "file\tright_shank\tleft_shank\nHuGaDB_v1_various_03_00.txt\tcorrupted\tok\n";
  const hugadb::CorruptionList list = hugadb::read_corruption_list(path);
  EXPECT_TRUE(hugadb::is_listed_corrupt(list, "/x/HuGaDB_v1_various_03_00.txt", "right_shank"));
  EXPECT_FALSE(hugadb::is_listed_corrupt(list, "/x/HuGaDB_v1_various_03_00.txt", "left_shank"));
  EXPECT_FALSE(hugadb::is_listed_corrupt(list, "/x/HuGaDB_v1_various_01_00.txt", "right_shank"));

  std::ofstream(path) << "file\tright_shank\nHuGaDB_v1_various_03_00.txt\tbroken\n";
  try {
    (void)hugadb::read_corruption_list(path);
    FAIL();
  } catch (const formats::RecordingError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "corrupted_gyro.tsv:2: right_shank: 'broken'");
  }
}

}  // namespace
