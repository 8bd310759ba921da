// The offline tables beside the recordings: recorded estimates (gait-export
// --estimates → gait-eval --recorded-estimates) and training logs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "gaitdds/offline/eval/recorded_answers.hpp"
#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/training/training_log.hpp"
#include "test_support.hpp"

namespace {

using namespace gaitdds::offline;

class OfflineTables : public gaitdds::test::TempDirTest {
 protected:
  void write_text(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
};

formats::RecordedAnswer answer(double time_s, std::uint32_t seq, double phase, int mode, const char* status) {
  formats::RecordedAnswer a;
  a.time_s = time_s;
  a.seq = seq;
  a.phase_percent = phase;
  a.phase_x = std::cos(phase * M_PI / 50.0);
  a.phase_y = std::sin(phase * M_PI / 50.0);
  a.slope_deg = 0.5;
  a.phase_status = status;
  a.mode = mode;
  a.probabilities = {0.9, 0.05, 0.05};
  a.mode_status = status;
  a.answer_age_ms = 0.8;
  return a;
}

TEST_F(OfflineTables, EstimateTablesReadBackExactly) {
  formats::EstimateTable table;
  table.rows.push_back(answer(0.005, 1, 12.5, 0, "valid"));
  table.rows.push_back(answer(0.010, 2, 13.1, -1, "input_gap"));
  table.rows.back().probabilities = {std::nan(""), std::nan(""), std::nan("")};
  table.rows.back().phase_failed_checks = 0x0880;
  formats::write_estimate_table(table, dir_ / "a.csv");
  const formats::EstimateTable back = formats::read_estimate_table(dir_ / "a.csv");
  ASSERT_EQ(back.rows.size(), 2U);
  EXPECT_EQ(back.rows[0].time_s, 0.005);
  EXPECT_EQ(back.rows[0].phase_x, table.rows[0].phase_x);
  EXPECT_EQ(back.rows[0].mode, 0);
  EXPECT_TRUE(back.rows[0].phase_valid() && back.rows[0].mode_valid());
  EXPECT_EQ(back.rows[1].mode, -1);
  EXPECT_TRUE(std::isnan(back.rows[1].probabilities[1]));
  EXPECT_EQ(back.rows[1].phase_failed_checks, 0x0880);
  EXPECT_EQ(back.rows[1].phase_status, "input_gap");
}

TEST_F(OfflineTables, EstimateTableErrorsNameTheFileLineAndColumn) {
  const std::string header =
      "time_s,seq,phase_percent,phase_x,phase_y,slope_deg,phase_status,phase_failed_checks,mode,p_lw,p_sa,p_sd,"
      "mode_status,mode_failed_checks,answer_age_ms\n";
  const std::pair<std::string, std::string> cases[] = {
      {"0,0,1,1,0,0,valid,0,LW,1,0,0,valid,0,1\n0,1,1,1,0,0,valid,0,LW,1,0,0,valid,0,1\n", "t.csv:3:1 (time_s)"},
      {"0,0,1,1,0,0,walking,0,LW,1,0,0,valid,0,1\n", "t.csv:2:7 (phase_status): 'walking' is not an estimate status"},
      {"0,0,1,1,0,0,valid,0,XX,1,0,0,valid,0,1\n", "t.csv:2:9 (mode): 'XX' is not LW, SA, SD or empty"},
      {"0,-1,1,1,0,0,valid,0,LW,1,0,0,valid,0,1\n", "t.csv:2:2 (seq): '-1' is not a whole number"},
      {"0,0,1,1,0,0,valid,0,LW,1,0,0\n", "t.csv:2: 12 fields, expected 15"},
  };
  for (const auto& [rows, expected] : cases) {
    write_text("t.csv", header + rows);
    try {
      (void)formats::read_estimate_table(dir_ / "t.csv");
      ADD_FAILURE() << "no error for " << rows;
    } catch (const formats::EstimateTableError& e) {
      gaitdds::test::expect_one_line_mentioning(e.what(), expected);
    }
  }
  write_text("r.csv", "time_s,acc_anterior_mps2\n");
  EXPECT_THROW((void)formats::read_estimate_table(dir_ / "r.csv"), formats::EstimateTableError);
  EXPECT_THROW((void)formats::read_estimate_table(dir_ / "absent.csv"), formats::EstimateTableError);
}

TEST_F(OfflineTables, OnlyValidAnswersAreScoredAndAlignedByTime) {
  formats::Recording r;
  r.metadata.sample_rate_hz = 200.0;
  for (int i = 0; i < 400; ++i) {
    r.time_s.push_back(i * 0.005);
    r.acc_mps2.push_back({0, 0, 0});
    r.gyro_radps.push_back({0, 0, 0});
    r.phase_percent.push_back(std::fmod(i * 0.5, 100.0));
    r.slope_deg.push_back(0.0);
    r.mode.push_back(formats::ModeLabel::LevelWalking);
  }
  formats::EstimateTable table;
  for (int i = 0; i < 400; ++i) {
    // 2 % phase error; the first 100 samples answered invalid with a wild phase.
    table.rows.push_back(answer(i * 0.005 + 1e-6, static_cast<std::uint32_t>(i), std::fmod(i * 0.5 + 2.0, 100.0), 0,
                                i < 100 ? "not_walking" : "valid"));
  }
  table.rows[0].phase_percent = 60.0;
  table.rows.push_back(answer(5.0, 400, 0.0, 0, "valid"));  // after the recording's end
  const eval::RecordedAnswerScores s = eval::score_recorded_answers(table, r, 10);
  const eval::Scores steady = s.phase.steady.scores();
  EXPECT_EQ(steady.phase_samples, 300U);
  EXPECT_NEAR(steady.phase_mae_percent, 2.0, 1e-9);
  EXPECT_EQ(s.mode.steady.scores().accuracy, 1.0);
  EXPECT_EQ(s.unmatched, 1U);
  EXPECT_EQ(s.phase_status[6], 301U);  // valid
  EXPECT_EQ(s.phase_status[3], 100U);  // not_walking
  EXPECT_EQ(s.steady_gait_samples, 400U);
  EXPECT_EQ(s.steady_gait_answered_valid, 300U);
}

TEST_F(OfflineTables, TrainingLogsReadBackAndNameTheirErrors) {
  {
    training::TrainingLogWriter log(dir_ / "log.csv");
    EXPECT_TRUE(log.add({1, 0.5, 0.6, 1, 0.6, 1.25}));
    EXPECT_TRUE(log.add({2, 0.4, 0.65, 1, 0.6, 1.5}));
  }
  const auto back = training::read_training_log(dir_ / "log.csv");
  ASSERT_EQ(back.size(), 2U);
  EXPECT_EQ(back[1].epoch, 2U);
  EXPECT_EQ(back[1].best_epoch, 1U);
  EXPECT_EQ(back[1].validation_loss, 0.65);
  write_text("bad.csv", "epoch,train_loss,validation_loss,best_epoch,best_validation_loss,seconds\n1.5,1,1,1,1,1\n");
  try {
    (void)training::read_training_log(dir_ / "bad.csv");
    ADD_FAILURE() << "no error for a fractional epoch";
  } catch (const training::TrainingLogError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "bad.csv:2:1 (epoch): '1.5' is not an epoch number");
  }
  EXPECT_THROW(training::TrainingLogWriter(dir_ / "missing" / "log.csv"), training::TrainingLogError);
}

}  // namespace
