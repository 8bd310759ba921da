#include <gtest/gtest.h>

#include <cmath>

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
