#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitdds/offline/eval/cross_validation.hpp"
#include "gaitdds/offline/eval/test_conditions.hpp"

namespace {

using namespace gaitdds::offline::eval;
using gaitdds::core::model::ModelKind;

std::vector<SubjectRecordings> subjects() {
  // Subject "c" has no phase labels (as a HuGaDB subject with a corrupted foot sensor).
  return {{"a", {"a1.csv", "a2.csv"}, true, true},
          {"b", {"b1.csv"}, true, true},
          {"c", {"c1.csv"}, false, true},
          {"d", {"d1.csv"}, true, true}};
}

TEST(CrossValidation, TheTestSubjectIsNeverTrainedOnNorWatchedByEarlyStopping) {
  const auto all = subjects();
  for (std::size_t test = 0; test < all.size(); ++test) {
    for (const ModelKind kind : {ModelKind::Estimator, ModelKind::Classifier}) {
      const FoldSplit split = leave_one_subject_out(all, test, kind, 1);
      for (const auto* set : {&split.train, &split.validation}) {
        for (const auto& path : *set) {
          EXPECT_NE(path.string()[0], all[test].subject[0]) << "fold " << all[test].subject;
        }
      }
      EXPECT_EQ(split.train.size() + split.validation.size(), 5U - all[test].paths.size());
      ASSERT_EQ(split.validation_subjects.size(), 1U);
    }
  }
}

TEST(CrossValidation, EarlyStoppingWatchesTheNextSubjectThatCarriesTheLabels) {
  const auto all = subjects();
  EXPECT_EQ(leave_one_subject_out(all, 1, ModelKind::Classifier, 1).validation_subjects, std::vector<std::string>{"c"});
  EXPECT_EQ(leave_one_subject_out(all, 1, ModelKind::Estimator, 1).validation_subjects,
            std::vector<std::string>{"d"});  // c has no phase labels
  EXPECT_EQ(leave_one_subject_out(all, 3, ModelKind::Classifier, 2).validation_subjects,
            (std::vector<std::string>{"a", "b"}));  // cyclic order
  // b and d would watch early stopping, and c alone, without phase labels, train.
  EXPECT_THROW((void)leave_one_subject_out(all, 0, ModelKind::Estimator, 2), CrossValidationError);
}

TEST(TestConditions, ATurnedSensorMeasuresTheTurnedVectors) {
  gaitdds::offline::formats::Recording r;
  r.time_s = {0.0};
  r.acc_mps2 = {{0.0, 9.81, 0.0}};   // gravity along the shank
  r.gyro_radps = {{0.0, 0.0, 2.0}};  // swinging about the right axis
  TestConditions c;
  ASSERT_TRUE(parse_rotation("anterior:90", c));
  const auto turned = apply_test_conditions(c, r);
  EXPECT_NEAR(turned.acc_mps2[0][1], 0.0, 1e-12);
  EXPECT_NEAR(turned.acc_mps2[0][2], 9.81, 1e-12);  // proximal → right, right-handed about anterior
  EXPECT_NEAR(turned.gyro_radps[0][1], -2.0, 1e-12);
  EXPECT_EQ(c.describe(), "turned 90° about anterior");
  for (const char* bad : {"up:10", "proximal", "proximal:ten", "right:200"}) {
    TestConditions ignored;
    EXPECT_FALSE(parse_rotation(bad, ignored)) << bad;
  }
}

TEST(TestConditions, ASlowerSensorKeepsTheGaitAndLosesWhatItCannotSample) {
  gaitdds::offline::formats::Recording r;
  r.metadata.sample_rate_hz = 200.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i / 200.0;
    r.time_s.push_back(t);
    // 1 Hz stride and a 35 Hz vibration a 40 Hz sensor cannot see.
    const double v = std::sin(2 * std::numbers::pi * t) + 0.5 * std::sin(2 * std::numbers::pi * 35.0 * t);
    r.acc_mps2.push_back({v, 0.0, 0.0});
    r.gyro_radps.push_back({0.0, 0.0, v});
  }
  TestConditions c;
  c.source_rate_hz = 40.0;
  const auto slow = apply_test_conditions(c, r);
  ASSERT_EQ(slow.size(), r.size());
  for (std::size_t i = 200; i < 1800; ++i) {
    EXPECT_NEAR(slow.acc_mps2[i][0], std::sin(2 * std::numbers::pi * r.time_s[i]), 0.05) << i;
  }
  EXPECT_EQ(c.describe(), "sampled at 40 Hz");
}

}  // namespace
