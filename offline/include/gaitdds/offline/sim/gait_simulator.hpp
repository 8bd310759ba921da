#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/sim/smooth_curves.hpp"

namespace gaitdds::offline::sim {

inline constexpr double kGravityMps2 = 9.81;

// How one simulated person walks. Defaults: an adult at a comfortable pace.
struct SubjectParameters {
  double stride_s = 1.1;               // one stride = two steps
  double level_stride_length_m = 1.4;  // ankle travel per stride on level ground
  double stair_going_m = 0.29;         // horizontal depth of one stair step
  double stance_fraction = 0.6;        // liftoff at this fraction of the stride (labelled 63 %)
  double angle_scale = 1.0;            // scales the shank-angle excursions (subject variation)
  double shank_length_m = 0.42;        // knee to ankle; the ankle hangs from the knee in swing
};

// How the IMU sits on the shank and what it measures.
struct SensorParameters {
  double height_above_ankle_m = 0.15;        // along the shank long axis
  double anterior_offset_m = 0.04;           // in front of the shank axis
  std::array<double, 3> misalignment_deg{};  // sensor frame turned about shank x, y, z (applied z·y·x)
  double acc_noise_mps2 = 0.05;              // white noise, standard deviation
  double gyro_noise_radps = 0.005;
  std::array<double, 3> acc_bias_mps2{};
  std::array<double, 3> gyro_bias_radps{};
  double acc_range_mps2 = 16.0 * kGravityMps2;  // readings saturate here
  double gyro_range_radps = 34.9;               // 2000 °/s
};

// The hand-held mode button: one press per change of gait mode (and one at
// the start of walking), off from the touchdown that starts the new mode by a
// human delay ~ N(mean, std), clipped to ±max.
struct ButtonParameters {
  bool enabled = true;
  double mean_delay_s = -0.2;  // negative: pressed during the swing before the touchdown
  double delay_std_s = 0.25;
  double max_delay_s = 0.8;
};

struct Segment {
  formats::ModeLabel mode = formats::ModeLabel::LevelWalking;  // LW, SA, SD or NW (standing)
  double duration_s = 10.0;                                    // rounded to whole strides
  double slope_deg = 30.0;                                     // stair slope for SA and SD, 15–45
  double stride_s = 0.0;                                       // 0: the subject's; else this pace (0.6–2.0 s)
  double turn_deg = 0.0;  // heading change over the segment (+ = to the left), LW or NW only
};

struct Scenario {
  std::vector<Segment> segments;
  SubjectParameters subject;
  SensorParameters sensor;
  ButtonParameters button;
  double sample_rate_hz = 200.0;
  double lead_in_s = 0.0;  // standing before the first segment (the second leg of a pair lags half a stride)
  std::uint64_t seed = 1;  // noise
  std::string subject_id = "sim";
  std::string side = "right";

  // Throws std::invalid_argument naming the bad field.
  void validate() const;
};

// Exact ground truth at one instant. World frame: x forward, y up, z to the
// right; the shank turns about z by angle_rad, positive = foot ahead of knee.
struct KinematicState {
  double angle_rad = 0.0;
  double angular_rate_radps = 0.0;
  double angular_acceleration_radps2 = 0.0;
  double yaw_rate_radps = 0.0;  // turning about the vertical, + = to the left
  std::array<double, 2> ankle_m{};
  std::array<double, 2> ankle_velocity_mps{};
  std::array<double, 2> ankle_acceleration_mps2{};
  double phase_percent = 0.0;  // NaN while standing
  formats::ModeLabel mode = formats::ModeLabel::LevelWalking;
  double slope_deg = 0.0;  // +ascent, −descent, NaN while standing
  bool in_stance = true;
  double stride_fraction = 0.0;  // 0 at touchdown, 1 at the next
};

// A kinematic model of the shank: per mode a shank-angle curve over the stride
// and an ankle trajectory (stance roll-over, swing with clearance and, on
// stairs, the rise of two steps), blended smoothly over one stride at every
// mode change. Everything the IMU measures follows from it by exact
// differentiation, so the signals are physically consistent by construction.
class GaitSimulator {
 public:
  explicit GaitSimulator(Scenario scenario);

  [[nodiscard]] double duration_s() const;
  [[nodiscard]] KinematicState state_at(double t_s) const;
  // Sensor position in the world frame (for checks against the accelerometer).
  [[nodiscard]] std::array<double, 2> sensor_position_m(double t_s) const;
  // Noise-free specific force and angular rate in the sensor frame.
  [[nodiscard]] std::pair<signal::Vec3, signal::Vec3> ideal_imu(double t_s) const;

  // The whole scenario sampled at sample_rate_hz, with noise, bias and
  // saturation, foot force sensors, button presses and exact labels.
  [[nodiscard]] formats::Recording simulate() const;

 private:
  struct Stride {
    double start_s;
    formats::ModeLabel from, to;
    double from_slope_deg, to_slope_deg;
    std::array<double, 2> ankle_start_m;
    // du/dt at touchdown and at the next; between them the pace changes smoothly.
    double start_rate_hz, end_rate_hz;
    std::size_t segment;  // index into segments_ (the lead-in has none: npos)
  };
  // Where a segment lies in time, for its turn.
  struct SegmentSpan {
    double start_s = 0.0;
    double duration_s = 0.0;
  };
  // The stride fraction u at t and its first two time derivatives.
  struct StrideClock {
    double u, rate, acceleration;
  };
  [[nodiscard]] const Stride& stride_at(double t_s) const;
  [[nodiscard]] static double duration_of(const Stride& stride);
  [[nodiscard]] static StrideClock clock_of(const Stride& stride, double t_s);
  [[nodiscard]] double yaw_rate_at(const Stride& stride, double t_s) const;
  [[nodiscard]] CurvePoint shank_angle(const Stride& stride, double u) const;
  [[nodiscard]] std::vector<formats::ModeLabel> button_presses(std::size_t samples) const;
  [[nodiscard]] std::pair<signal::Vec3, signal::Vec3> imu_of(const KinematicState& s) const;

  Scenario scenario_;
  std::vector<Stride> strides_;
  std::vector<SegmentSpan> segment_spans_;
  std::array<std::array<double, 3>, 3> misalignment_{};  // rows: sensor axes in shank coordinates
};

}  // namespace gaitdds::offline::sim
