// The simulator's physics: its IMU follows from its kinematic model exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "gaitdds/offline/sim/gait_simulator.hpp"

using namespace gaitdds::core;
using namespace gaitdds::offline;
using namespace gaitdds::offline::sim;
using formats::ModeLabel;

namespace {

// Mode changes and changes of pace (slower up the stairs, faster after).
Scenario walk_with_transitions() {
  Scenario s;
  s.segments = {{ModeLabel::NotWalking, 3.0, 30.0},       {ModeLabel::LevelWalking, 8.0, 30.0},
                {ModeLabel::StairAscent, 8.0, 35.0, 1.3}, {ModeLabel::LevelWalking, 5.0, 30.0, 0.9},
                {ModeLabel::StairDescent, 8.0, 20.0},     {ModeLabel::NotWalking, 3.0, 30.0}};
  return s;
}

// Touchdowns: where the stride fraction wraps from near 1 back to near 0.
std::vector<double> touchdown_times(const GaitSimulator& sim, double dt) {
  std::vector<double> times;
  double previous = sim.state_at(0.0).stride_fraction;
  for (double t = dt; t < sim.duration_s(); t += dt) {
    const double u = sim.state_at(t).stride_fraction;
    if (u < previous) {
      times.push_back(t);
    }
    previous = u;
  }
  return times;
}

double norm(const signal::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

TEST(GaitSimulator, IntegratedAngularRateReproducesTheShankAngle) {
  const GaitSimulator sim(walk_with_transitions());
  const double dt = 1e-3;
  double integrated = sim.state_at(0.0).angle_rad;
  double previous_rate = sim.ideal_imu(0.0).second[2];
  double worst_deg = 0.0;
  for (double t = dt; t < sim.duration_s(); t += dt) {
    const double rate = sim.ideal_imu(t).second[2];
    integrated += 0.5 * (rate + previous_rate) * dt;
    previous_rate = rate;
    worst_deg = std::max(worst_deg, std::abs(integrated - sim.state_at(t).angle_rad) * 180.0 / std::numbers::pi);
  }
  EXPECT_LT(worst_deg, 0.05);
}

TEST(GaitSimulator, ASensorAtRestReadsGravityWhateverItsMisalignment) {
  Scenario s = walk_with_transitions();
  const GaitSimulator aligned(s);
  const auto [acc, gyro] = aligned.ideal_imu(1.0);  // standing
  EXPECT_NEAR(acc[0], 0.0, 1e-12);
  EXPECT_NEAR(acc[1], kGravityMps2, 1e-12) << "specific force points up the shank";
  EXPECT_NEAR(acc[2], 0.0, 1e-12);
  EXPECT_EQ(norm(gyro), 0.0);

  s.sensor.misalignment_deg = {15.0, -15.0, 10.0};
  const GaitSimulator tilted(s);
  const auto [tilted_acc, tilted_gyro] = tilted.ideal_imu(1.0);
  EXPECT_NEAR(norm(tilted_acc), kGravityMps2, 1e-12);
  EXPECT_LT(tilted_acc[1], kGravityMps2 - 0.1) << "misalignment moves gravity onto other axes";
}

TEST(GaitSimulator, AccelerometerIsTheSecondDerivativeOfSensorPositionPlusGravity) {
  const GaitSimulator sim(walk_with_transitions());
  const double h = 1e-4;
  double worst = 0.0;
  for (double t = 3.3; t < sim.duration_s() - 3.5; t += 0.0137) {
    const auto before = sim.sensor_position_m(t - h);
    const auto at = sim.sensor_position_m(t);
    const auto after = sim.sensor_position_m(t + h);
    const double ax = (after[0] - 2.0 * at[0] + before[0]) / (h * h);
    const double ay = (after[1] - 2.0 * at[1] + before[1]) / (h * h) + kGravityMps2;
    const double angle = sim.state_at(t).angle_rad;
    // World → shank frame: Rᵀ(φ).
    const double fx = std::cos(angle) * ax + std::sin(angle) * ay;
    const double fy = -std::sin(angle) * ax + std::cos(angle) * ay;
    const signal::Vec3 acc = sim.ideal_imu(t).first;
    worst = std::max({worst, std::abs(fx - acc[0]), std::abs(fy - acc[1]), std::abs(acc[2])});
  }
  EXPECT_LT(worst, 0.01) << "m/s²";
}

// A jump does not shrink when the sampling step halves; a continuous signal's
// largest sample-to-sample change does (by about half).
TEST(GaitSimulator, MotionIsContinuousAcrossStridesAndModeChanges) {
  const GaitSimulator sim(walk_with_transitions());
  const auto largest_steps = [&](double dt) {
    std::pair<double, double> worst{0.0, 0.0};  // angular rate, specific force
    auto previous = sim.ideal_imu(0.0);
    for (double t = dt; t < sim.duration_s(); t += dt) {
      const auto now = sim.ideal_imu(t);
      worst.first = std::max(worst.first, std::abs(now.second[2] - previous.second[2]));
      worst.second =
          std::max(worst.second, norm({now.first[0] - previous.first[0], now.first[1] - previous.first[1], 0}));
      previous = now;
    }
    return worst;
  };
  const auto coarse = largest_steps(1e-3);
  const auto fine = largest_steps(0.5e-3);
  EXPECT_LT(fine.first, 0.6 * coarse.first) << "a jump in angular rate";
  EXPECT_LT(fine.second, 0.6 * coarse.second) << "a jump in acceleration";
}

TEST(GaitSimulator, LabelsFollowThePaper) {
  Scenario s = walk_with_transitions();
  const GaitSimulator sim(s);
  const double stride = s.subject.stride_s;
  const double walking_start = 3.3;  // 3 strides of standing (3.0 s rounds to 3 strides of 1.1 s)
  const KinematicState touchdown = sim.state_at(walking_start + 2 * stride);
  EXPECT_NEAR(touchdown.phase_percent, 0.0, 1e-9);
  EXPECT_EQ(touchdown.mode, ModeLabel::LevelWalking);
  EXPECT_EQ(touchdown.slope_deg, 0.0);
  const KinematicState liftoff = sim.state_at(walking_start + 2 * stride + s.subject.stance_fraction * stride);
  EXPECT_NEAR(liftoff.phase_percent, 63.0, 1e-6);
  EXPECT_FALSE(liftoff.in_stance);
  EXPECT_NEAR(sim.state_at(walking_start + 2.999 * stride).phase_percent, 99.9, 0.1);
  EXPECT_TRUE(std::isnan(sim.state_at(1.0).phase_percent)) << "no gait phase while standing";
  EXPECT_TRUE(std::isnan(sim.state_at(1.0).slope_deg));

  const formats::Recording r = sim.simulate();
  bool saw_ascent = false;
  bool saw_descent = false;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.mode[i] == ModeLabel::StairAscent) {
      saw_ascent = true;
      ASSERT_EQ(r.slope_deg[i], 35.0);
    }
    if (r.mode[i] == ModeLabel::StairDescent) {
      saw_descent = true;
      ASSERT_EQ(r.slope_deg[i], -20.0);
    }
  }
  EXPECT_TRUE(saw_ascent && saw_descent);
}

TEST(GaitSimulator, ClimbsOnStairsAndStaysLevelOnTheFloor) {
  Scenario s;
  s.segments = {{ModeLabel::StairAscent, 11.0, 30.0}};
  const GaitSimulator up(s);
  const double rise_per_stride = 2.0 * s.subject.stair_going_m * std::tan(30.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(up.state_at(5 * s.subject.stride_s).ankle_m[1], 5 * rise_per_stride, 1e-9);
  s.segments = {{ModeLabel::LevelWalking, 11.0, 30.0}};
  const GaitSimulator level(s);
  EXPECT_NEAR(level.state_at(5 * s.subject.stride_s).ankle_m[1], 0.0, 1e-12);
  EXPECT_NEAR(level.state_at(5 * s.subject.stride_s).ankle_m[0], 5 * s.subject.level_stride_length_m, 1e-9);
}

TEST(GaitSimulator, SwingIsTheLargePositiveAngularRate) {
  Scenario s;
  s.segments = {{ModeLabel::LevelWalking, 11.0, 30.0}};
  const GaitSimulator sim(s);
  double peak = 0.0;
  double peak_phase = 0.0;
  for (double t = 2.2; t < 3.3; t += 0.005) {
    const double rate = sim.ideal_imu(t).second[2];
    if (rate > peak) {
      peak = rate;
      peak_phase = sim.state_at(t).phase_percent;
    }
  }
  EXPECT_GT(peak, 4.0) << "rad/s: about 300-450 °/s in mid-swing";
  EXPECT_LT(peak, 9.0);
  EXPECT_GT(peak_phase, 63.0) << "the peak comes after liftoff";
}

TEST(GaitSimulator, NoiseIsSeededAndReadingsSaturate) {
  Scenario s;
  s.segments = {{ModeLabel::LevelWalking, 5.0, 30.0}};
  s.seed = 4;
  const formats::Recording a = GaitSimulator(s).simulate();
  const formats::Recording b = GaitSimulator(s).simulate();
  EXPECT_EQ(a.acc_mps2, b.acc_mps2);
  EXPECT_EQ(a.heel_force, b.heel_force);
  s.seed = 5;
  EXPECT_NE(GaitSimulator(s).simulate().acc_mps2, a.acc_mps2);

  s.sensor.acc_range_mps2 = 2.0 * kGravityMps2;
  s.sensor.gyro_range_radps = 3.0;
  const formats::Recording clipped = GaitSimulator(s).simulate();
  double max_acc = 0.0;
  double max_gyro = 0.0;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      max_acc = std::max(max_acc, std::abs(clipped.acc_mps2[i][k]));
      max_gyro = std::max(max_gyro, std::abs(clipped.gyro_radps[i][k]));
    }
  }
  EXPECT_EQ(max_gyro, 3.0);
  EXPECT_LE(max_acc, 2.0 * kGravityMps2);
}

TEST(GaitSimulator, FootForceSensorsCarryLoadOnlyInStance) {
  Scenario s;
  s.segments = {{ModeLabel::LevelWalking, 11.0, 30.0}};
  s.seed = 2;
  const GaitSimulator sim(s);
  const formats::Recording r = sim.simulate();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double sum = r.heel_force[i] + r.ball_force[i] + r.toe_force[i];
    if (!sim.state_at(r.time_s[i]).in_stance) {
      ASSERT_LT(sum, 40.0) << "swing at t=" << r.time_s[i];
    }
  }
  // Mid-stance is loaded.
  const std::size_t mid_stance = static_cast<std::size_t>((2 * s.subject.stride_s + 0.3 * s.subject.stride_s) * 200);
  EXPECT_GT(r.heel_force[mid_stance] + r.ball_force[mid_stance] + r.toe_force[mid_stance], 300.0);
}

TEST(GaitSimulator, RejectsBadScenariosByField) {
  Scenario s;
  EXPECT_THROW(GaitSimulator{s}, std::invalid_argument);  // no segments
  s.segments = {{ModeLabel::StairAscent, 10.0, 70.0}};
  try {
    GaitSimulator{s};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segments[0].slope_deg"), std::string::npos) << e.what();
  }
  s.segments = {{ModeLabel::LevelWalking, 10.0, 30.0}};
  s.subject.stride_s = 3.0;
  EXPECT_THROW(GaitSimulator{s}, std::invalid_argument);
}

TEST(GaitSimulator, TheButtonIsPressedOncePerModeChangeWithAHumanDelay) {
  Scenario s = walk_with_transitions();
  s.seed = 11;
  const GaitSimulator sim(s);
  const formats::Recording r = sim.simulate();
  ASSERT_EQ(r.button.size(), r.size());
  std::vector<std::pair<double, ModeLabel>> presses;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.button[i] != ModeLabel::Unlabelled) {
      presses.emplace_back(r.time_s[i], r.button[i]);
    }
  }
  // NW → LW → SA → LW → SD → NW: four presses (standing has no button).
  ASSERT_EQ(presses.size(), 4U);
  const std::vector<ModeLabel> expected{ModeLabel::LevelWalking, ModeLabel::StairAscent, ModeLabel::LevelWalking,
                                        ModeLabel::StairDescent};
  for (std::size_t k = 0; k < presses.size(); ++k) {
    EXPECT_EQ(presses[k].second, expected[k]);
    // The true change is the first sample labelled with the pressed mode near the press.
    double nearest_change = 1e9;
    for (std::size_t i = 1; i < r.size(); ++i) {
      if (r.mode[i] == presses[k].second && r.mode[i - 1] != presses[k].second) {
        nearest_change = std::min(nearest_change, std::abs(r.time_s[i] - presses[k].first));
      }
    }
    EXPECT_LE(nearest_change, s.button.max_delay_s + 1e-9) << "press " << k;
  }
  s.button.enabled = false;
  EXPECT_TRUE(GaitSimulator(s).simulate().button.empty());
}

TEST(GaitSimulator, PaceChangesSmoothlyFromOneStrideDurationToTheNext) {
  Scenario s;
  s.segments = {{ModeLabel::LevelWalking, 11.0, 30.0, 1.1}, {ModeLabel::LevelWalking, 9.0, 30.0, 0.9}};
  const GaitSimulator sim(s);
  const std::vector<double> touchdowns = touchdown_times(sim, 1e-4);
  ASSERT_EQ(touchdowns.size(), 19U);  // 10 + 10 strides; touchdowns[k] starts stride k + 1
  EXPECT_NEAR(touchdowns[1] - touchdowns[0], 1.1, 1e-3);
  EXPECT_NEAR(touchdowns[10] - touchdowns[9], 2.0 / (1.0 / 1.1 + 1.0 / 0.9), 1e-3)
      << "the first stride of the new pace changes it smoothly";
  EXPECT_NEAR(touchdowns[18] - touchdowns[17], 0.9, 1e-3);
}

TEST(GaitSimulator, ATurnAddsItsYawRateAndAStartDelayKeepsTheLegStanding) {
  Scenario s;
  s.segments = {{ModeLabel::NotWalking, 2.2, 30.0},
                {ModeLabel::StairAscent, 4.4, 30.0},
                {ModeLabel::LevelWalking, 2.2, 30.0, 0.0, 180.0},  // a landing between two flights
                {ModeLabel::StairAscent, 4.4, 30.0}};
  s.lead_in_s = 0.55;
  const GaitSimulator sim(s);
  const double dt = 1e-3;
  double heading_deg = 0.0;
  double largest_lateral = 0.0;
  for (double t = 0.0; t < sim.duration_s(); t += dt) {
    const auto [acc, gyro] = sim.ideal_imu(t);
    const double angle = sim.state_at(t).angle_rad;
    heading_deg += (gyro[0] * std::sin(angle) + gyro[1] * std::cos(angle)) * dt * 180.0 / std::numbers::pi;
    const bool turning = sim.state_at(t).yaw_rate_radps != 0.0;
    if (!turning) {
      ASSERT_EQ(acc[2], 0.0) << "lateral force outside the turn at t = " << t;
    }
    largest_lateral = std::max(largest_lateral, std::abs(acc[2]));
  }
  EXPECT_NEAR(heading_deg, 180.0, 0.5);
  EXPECT_GT(largest_lateral, 0.5) << "the turn's centripetal acceleration";
  EXPECT_EQ(sim.state_at(0.5).mode, ModeLabel::NotWalking);
  EXPECT_NEAR(sim.duration_s(), 0.55 + 12 * 1.1, 1e-9);

  s.segments[1].turn_deg = 90.0;
  EXPECT_THROW(GaitSimulator{s}, std::invalid_argument) << "turning on stairs";
  s.segments[1].turn_deg = 0.0;
  s.segments[1].stride_s = 2.5;
  EXPECT_THROW(GaitSimulator{s}, std::invalid_argument);
}
