#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gaitdds/offline/import/sensor_changes.hpp"
#include "gaitdds/offline/training/augmentation.hpp"

using gaitdds::core::signal::Vec3;
namespace offline = gaitdds::offline;
using offline::formats::ModeLabel;
using offline::formats::Recording;
using offline::training::augment_recordings;
using offline::training::AugmentationOptions;

namespace {

// Two seconds of a 1 Hz swing at 200 Hz, labelled level walking.
Recording swinging_walk(const std::string& subject, const std::string& device, double amplitude) {
  Recording r;
  r.metadata.subject = subject;
  r.metadata.device_id = device;
  for (int i = 0; i < 400; ++i) {
    const double t = i / 200.0;
    r.time_s.push_back(t);
    r.acc_mps2.push_back({amplitude * std::sin(6.283 * t), 9.81, 0.5 * std::cos(6.283 * t)});
    r.gyro_radps.push_back({0.2, 0.1, amplitude * std::cos(6.283 * t)});
    r.phase_percent.push_back(std::fmod(100.0 * t, 100.0));
    r.slope_deg.push_back(0.0);
    r.mode.push_back(ModeLabel::LevelWalking);
  }
  return r;
}

double length_of(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Whether two recordings were turned alike: one rotation keeps the dot
// product of any two vectors, two different ones do not.
bool same_turn(const Recording& original_a, const Recording& turned_a, const Recording& original_b,
               const Recording& turned_b) {
  for (std::size_t i = 0; i < 400; i += 37) {
    const auto dot = [](const Vec3& u, const Vec3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
    if (std::abs(dot(original_a.acc_mps2[i], original_b.acc_mps2[i]) -
                 dot(turned_a.acc_mps2[i], turned_b.acc_mps2[i])) > 1e-9) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(SensorChanges, ATurnKeepsTheVectorsLengthAndTheLabels) {
  const Recording original = swinging_walk("s1", "right", 3.0);
  Recording turned = original;
  offline::import::turn_sensor(turned, 1, 15.0);
  for (std::size_t i = 0; i < original.size(); ++i) {
    EXPECT_NEAR(length_of(turned.acc_mps2[i]), length_of(original.acc_mps2[i]), 1e-12);
    EXPECT_NEAR(length_of(turned.gyro_radps[i]), length_of(original.gyro_radps[i]), 1e-12);
    EXPECT_DOUBLE_EQ(turned.acc_mps2[i][1], original.acc_mps2[i][1]);  // the axis of the turn stays
  }
  EXPECT_EQ(turned.phase_percent, original.phase_percent);
  EXPECT_NE(turned.acc_mps2[10][0], original.acc_mps2[10][0]);
}

TEST(SensorChanges, AStretchedWalkIsTheSameWalkAtAnotherCadence) {
  const Recording original = swinging_walk("s1", "right", 3.0);  // a 1 Hz swing, phase 100 % per second
  for (const double factor : {1.1, 0.9}) {
    Recording slower = original;
    offline::import::stretch_time(slower, factor);
    ASSERT_NO_THROW(slower.validate());
    ASSERT_EQ(slower.size(), static_cast<std::size_t>(399 * factor + 1e-9) + 1) << factor;
    EXPECT_DOUBLE_EQ(slower.time_s[1] - slower.time_s[0], 1.0 / 200.0);
    for (std::size_t n = 40; n + 40 < slower.size(); n += 13) {
      const double t = static_cast<double>(n) / 200.0 / factor;  // where the original walk was
      // The swing at 1/factor Hz; its angular rate divided by the factor, so its angles stay.
      EXPECT_NEAR(slower.gyro_radps[n][2], 3.0 * std::cos(6.283 * t) / factor, 2e-3) << factor << " " << n;
      EXPECT_NEAR(slower.acc_mps2[n][0], 3.0 * std::sin(6.283 * t), 2e-3);
      EXPECT_NEAR(slower.acc_mps2[n][1], 9.81, 1e-9);
      const double phase_error = std::remainder(slower.phase_percent[n] - 100.0 * t, 100.0);
      EXPECT_NEAR(phase_error, 0.0, 1e-6) << n;
    }
    EXPECT_EQ(slower.mode, std::vector<ModeLabel>(slower.size(), ModeLabel::LevelWalking));
  }
}

TEST(SensorChanges, AStretchedPhaseGoesTheShortWayRoundAtTheStrideBoundary) {
  Recording r = swinging_walk("s1", "right", 3.0);
  r.phase_percent[199] = 99.8;
  r.phase_percent[200] = 0.3;
  r.button.assign(r.size(), ModeLabel::Unlabelled);
  r.button[100] = ModeLabel::StairAscent;
  offline::import::stretch_time(r, 2.0);
  EXPECT_NEAR(r.phase_percent[399], 0.05, 1e-9);  // halfway from 99.8 to 0.3, not 50
  EXPECT_EQ(r.button[200], ModeLabel::StairAscent);
  EXPECT_EQ(std::count(r.button.begin(), r.button.end(), ModeLabel::StairAscent), 1);
  EXPECT_THROW(offline::import::stretch_time(r, 2.5), std::invalid_argument);
}

TEST(Augmentation, EachCopyIsADeviceOfItsOwnWithTheSameLabelsWithinTheDrawnLimits) {
  const std::vector<Recording> recordings = {swinging_walk("s1", "right", 3.0), swinging_walk("s2", "right", 2.0),
                                             swinging_walk("s1", "right", 2.5), swinging_walk("s1", "left", 3.0)};
  AugmentationOptions options;
  options.copies = 2;
  options.rotation_deg = 15.0;
  options.source_rates_hz = {40.0, 50.0};
  const auto out = augment_recordings(options, recordings);
  ASSERT_EQ(out.recordings.size(), 8U);
  ASSERT_EQ(out.alterations.size(), 6U);  // three devices, two copies
  for (const auto& a : out.alterations) {
    for (const double deg : a.turn_deg) {
      EXPECT_LE(std::abs(deg), 15.0);
    }
    EXPECT_TRUE(a.source_rate_hz == 40.0 || a.source_rate_hz == 50.0);
  }
  EXPECT_NE(out.alterations[0].turn_deg[0], out.alterations[1].turn_deg[0]);
  for (std::size_t k = 0; k < out.recordings.size(); ++k) {
    const Recording& copy = out.recordings[k];
    const Recording& source = recordings[out.source_index[k]];
    EXPECT_EQ(copy.metadata.subject, source.metadata.subject);
    EXPECT_EQ(copy.metadata.device_id.rfind(source.metadata.device_id + "+copy", 0), 0U) << copy.metadata.device_id;
    EXPECT_EQ(copy.mode, source.mode);
    EXPECT_EQ(copy.size(), source.size());
    EXPECT_TRUE(std::isnan(copy.acc_mps2.back()[0]));  // the resampling's tail: a gap, not invented data
  }
  // Devices in sorted order: s1/left (input 3), then s1/right (inputs 0 and 2), then s2/right.
  EXPECT_EQ(out.source_index[0], 3U);
  EXPECT_EQ(out.source_index[1], 0U);
  EXPECT_EQ(out.source_index[2], 2U);
}

TEST(Augmentation, OneDevicesRecordingsAreTurnedAlikeAndAnotherDevicesOtherwise) {
  const std::vector<Recording> recordings = {swinging_walk("s1", "right", 3.0), swinging_walk("s2", "right", 2.0),
                                             swinging_walk("s1", "right", 2.5)};
  AugmentationOptions options;
  options.copies = 1;
  options.rotation_deg = 15.0;
  const auto out = augment_recordings(options, recordings);
  ASSERT_EQ(out.source_index, (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_TRUE(same_turn(recordings[0], out.recordings[0], recordings[2], out.recordings[1]));
  EXPECT_FALSE(same_turn(recordings[0], out.recordings[0], recordings[1], out.recordings[2]));
  EXPECT_FALSE(std::isnan(out.recordings[0].acc_mps2.back()[0]));  // no resampling asked for
}

TEST(Augmentation, EachCopyWalksAtACadenceWithinTheDrawnLimitsAndTheOtherDrawsStay) {
  const std::vector<Recording> recordings = {swinging_walk("s1", "right", 3.0), swinging_walk("s2", "right", 2.0)};
  AugmentationOptions options;
  options.copies = 3;
  options.rotation_deg = 10.0;
  const auto unstretched = augment_recordings(options, recordings);
  options.time_stretch_percent = 15.0;
  const auto out = augment_recordings(options, recordings);
  ASSERT_EQ(out.alterations.size(), 6U);
  for (std::size_t k = 0; k < out.alterations.size(); ++k) {
    const auto& a = out.alterations[k];
    EXPECT_GE(a.duration_factor, 0.85);
    EXPECT_LE(a.duration_factor, 1.15);
    EXPECT_NE(a.duration_factor, 1.0);
    EXPECT_EQ(out.recordings[k].size(), static_cast<std::size_t>(399 * a.duration_factor + 1e-9) + 1);
    EXPECT_NE(a.describe().find(", stretched in time x"), std::string::npos) << a.describe();
  }
  // The turns of the first device's first copy are drawn before its stretch, as without one.
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(out.alterations[0].turn_deg[axis], unstretched.alterations[0].turn_deg[axis]);
  }
}

TEST(Augmentation, TheDrawsDependOnTheSeedAndTheDevicesNotOnTheOrderOfTheFiles) {
  const std::vector<Recording> forward = {swinging_walk("s1", "right", 3.0), swinging_walk("s2", "right", 2.0)};
  const std::vector<Recording> backward = {forward[1], forward[0]};
  AugmentationOptions options;
  options.copies = 1;
  options.rotation_deg = 10.0;
  const auto a = augment_recordings(options, forward);
  const auto b = augment_recordings(options, backward);
  ASSERT_EQ(a.alterations.size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.alterations[k].describe(), b.alterations[k].describe());
  }
  options.seed = 2;
  EXPECT_NE(augment_recordings(options, forward).alterations[0].describe(), a.alterations[0].describe());
  options.copies = 0;
  EXPECT_TRUE(augment_recordings(options, forward).recordings.empty());
}
