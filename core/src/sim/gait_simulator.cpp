#include "gaitdds/core/sim/gait_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "gaitdds/core/sim/smooth_curves.hpp"

namespace gaitdds::core::sim {

namespace {

using io::ModeLabel;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kReferenceSlopeDeg = 30.0;  // the stair curves below are drawn for 30°

// Sagittal shank angle over one stride in degrees, positive = foot ahead of
// the knee; touchdown at u = 0, liftoff near u = 0.6. Drawn after published
// mean shank kinematics: level walking swings from about −42° at toe-off to
// +28° late in swing; on stairs the knee stays flexed and the excursions shrink
// (ascent) or shift forward (descent).
const PeriodicCurve& level_walking_angle() {
  static const PeriodicCurve curve({{0.00, 20},
                                    {0.10, 12},
                                    {0.20, 5},
                                    {0.30, -3},
                                    {0.40, -12},
                                    {0.50, -25},
                                    {0.60, -42},
                                    {0.70, -30},
                                    {0.80, 0},
                                    {0.90, 28},
                                    {0.95, 25}},
                                   5);
  return curve;
}
const PeriodicCurve& stair_ascent_angle_30deg() {
  static const PeriodicCurve curve({{0.00, 5},
                                    {0.10, 3},
                                    {0.20, -2},
                                    {0.30, -8},
                                    {0.40, -15},
                                    {0.50, -22},
                                    {0.60, -28},
                                    {0.70, -15},
                                    {0.80, 10},
                                    {0.90, 15},
                                    {0.95, 10}},
                                   5);
  return curve;
}
const PeriodicCurve& stair_descent_angle_30deg() {
  static const PeriodicCurve curve({{0.00, 8},
                                    {0.10, 4},
                                    {0.20, -5},
                                    {0.30, -15},
                                    {0.40, -25},
                                    {0.50, -35},
                                    {0.60, -38},
                                    {0.70, -25},
                                    {0.80, -5},
                                    {0.90, 12},
                                    {0.95, 12}},
                                   5);
  return curve;
}

CurvePoint scaled(CurvePoint p, double factor) { return {p.value * factor, p.first * factor, p.second * factor}; }

CurvePoint mix(const CurvePoint& a, const CurvePoint& b, double w) {
  return {a.value + w * (b.value - a.value), a.first + w * (b.first - a.first), a.second + w * (b.second - a.second)};
}

// Shank angle in rad (derivatives per unit of stride fraction).
CurvePoint mode_angle(ModeLabel mode, double slope_deg, double u, double angle_scale) {
  if (mode == ModeLabel::NotWalking) {
    return {};
  }
  const CurvePoint level = level_walking_angle().at(u);
  CurvePoint angle = level;
  if (mode == ModeLabel::StairAscent || mode == ModeLabel::StairDescent) {
    // Stairs of slope → 0 become level walking; steeper stairs exaggerate the difference.
    const CurvePoint stairs =
        (mode == ModeLabel::StairAscent ? stair_ascent_angle_30deg() : stair_descent_angle_30deg()).at(u);
    angle = mix(level, stairs, slope_deg / kReferenceSlopeDeg);
  }
  return scaled(angle, angle_scale * kDegToRad);
}

struct AnkleShape {
  double displacement_m = 0.0;  // forward travel per stride
  double rise_m = 0.0;          // height gained per stride
  double clearance_m = 0.0;     // extra lift in mid-swing
  double rollover_m = 0.0;      // forward travel during stance (heel to toe)
};

AnkleShape ankle_shape(ModeLabel mode, double slope_deg, const SubjectParameters& subject) {
  const double stair_rise = 2.0 * subject.stair_going_m * std::tan(slope_deg * kDegToRad);
  switch (mode) {
    case ModeLabel::StairAscent:
      return {2.0 * subject.stair_going_m, stair_rise, 0.12, 0.03};
    case ModeLabel::StairDescent:
      return {2.0 * subject.stair_going_m, -stair_rise, 0.06, 0.03};
    case ModeLabel::NotWalking:
      return {};
    default:
      return {subject.level_stride_length_m, 0.0, 0.08, 0.10};
  }
}

AnkleShape average(const AnkleShape& a, const AnkleShape& b) {
  return {0.5 * (a.displacement_m + b.displacement_m), 0.5 * (a.rise_m + b.rise_m),
          0.5 * (a.clearance_m + b.clearance_m), 0.5 * (a.rollover_m + b.rollover_m)};
}

// A minimum-jerk step over [start, end] of the stride fraction, derivatives per unit u.
CurvePoint step_over(double u, double start, double end) {
  const double span = end - start;
  const CurvePoint s = minimum_jerk_step((u - start) / span);
  return {s.value, s.first / span, s.second / (span * span)};
}

CurvePoint bump_over(double u, double start, double end) {
  const double span = end - start;
  const CurvePoint s = smooth_bump((u - start) / span);
  return {s.value, s.first / span, s.second / (span * span)};
}

double phase_label(double u, double stance_fraction) {
  return u < stance_fraction ? 63.0 * u / stance_fraction
                             : 63.0 + 37.0 * (u - stance_fraction) / (1.0 - stance_fraction);
}

double slope_label(ModeLabel mode, double slope_deg) {
  switch (mode) {
    case ModeLabel::StairAscent:
      return slope_deg;
    case ModeLabel::StairDescent:
      return -slope_deg;
    case ModeLabel::NotWalking:
      return kNaN;
    default:
      return 0.0;
  }
}

using Matrix3 = std::array<std::array<double, 3>, 3>;

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 c{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 3; ++k) {
        c[i][j] += a[i][k] * b[k][j];
      }
    }
  }
  return c;
}

// Rows are the sensor axes in shank coordinates, for a sensor turned by
// R = Rz(γ) Ry(β) Rx(α) relative to the shank: reading = Rᵀ · shank vector.
Matrix3 sensor_axes(const std::array<double, 3>& misalignment_deg) {
  const double a = misalignment_deg[0] * kDegToRad;
  const double b = misalignment_deg[1] * kDegToRad;
  const double g = misalignment_deg[2] * kDegToRad;
  const Matrix3 rx{{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}};
  const Matrix3 ry{{{std::cos(b), 0, std::sin(b)}, {0, 1, 0}, {-std::sin(b), 0, std::cos(b)}}};
  const Matrix3 rz{{{std::cos(g), -std::sin(g), 0}, {std::sin(g), std::cos(g), 0}, {0, 0, 1}}};
  const Matrix3 r = multiply(rz, multiply(ry, rx));
  Matrix3 transposed{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      transposed[i][j] = r[j][i];
    }
  }
  return transposed;
}

Vec3 apply(const Matrix3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) {
    throw std::invalid_argument("scenario: " + field + " " + rule);
  }
}

}  // namespace

void Scenario::validate() const {
  require(!segments.empty(), "segments", "needs at least one segment");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const std::string name = "segments[" + std::to_string(i) + "]";
    require(s.duration_s > 0.0, name + ".duration_s", "must be > 0");
    require(s.mode != ModeLabel::Unlabelled, name + ".mode", "must be LW, SA, SD or NW");
    require(s.slope_deg > 0.0 && s.slope_deg <= 50.0, name + ".slope_deg", "must be in (0, 50]");
  }
  require(subject.stride_s >= 0.6 && subject.stride_s <= 2.0, "subject.stride_s", "must be in [0.6, 2.0]");
  require(subject.stance_fraction > 0.4 && subject.stance_fraction < 0.8, "subject.stance_fraction",
          "must be in (0.4, 0.8)");
  require(subject.level_stride_length_m > 0.0 && subject.stair_going_m > 0.0, "subject stride lengths", "must be > 0");
  require(subject.angle_scale > 0.0, "subject.angle_scale", "must be > 0");
  require(sensor.height_above_ankle_m > 0.0, "sensor.height_above_ankle_m", "must be > 0");
  for (const double m : sensor.misalignment_deg) {
    require(std::abs(m) <= 45.0, "sensor.misalignment_deg", "must be within ±45°");
  }
  require(sensor.acc_range_mps2 > 0.0 && sensor.gyro_range_radps > 0.0, "sensor ranges", "must be > 0");
  require(sample_rate_hz > 0.0, "sample_rate_hz", "must be > 0");
  require(button.delay_std_s >= 0.0 && button.max_delay_s >= 0.0, "button delays", "must be >= 0");
  require(side == "left" || side == "right", "side", "must be left or right");
}

GaitSimulator::GaitSimulator(Scenario scenario) : scenario_(std::move(scenario)) {
  scenario_.validate();
  misalignment_ = sensor_axes(scenario_.sensor.misalignment_deg);
  const SubjectParameters& subject = scenario_.subject;
  double start_s = 0.0;
  std::array<double, 2> ankle{0.0, 0.0};
  ModeLabel previous = scenario_.segments.front().mode;
  double previous_slope = scenario_.segments.front().slope_deg;
  for (const Segment& segment : scenario_.segments) {
    const auto count = std::max<long>(1, std::lround(segment.duration_s / subject.stride_s));
    for (long k = 0; k < count; ++k) {
      strides_.push_back({start_s, previous, segment.mode, previous_slope, segment.slope_deg, ankle});
      const AnkleShape shape = average(ankle_shape(previous, previous_slope, subject),
                                       ankle_shape(segment.mode, segment.slope_deg, subject));
      ankle[0] += shape.displacement_m;
      ankle[1] += shape.rise_m;
      start_s += subject.stride_s;
      previous = segment.mode;
      previous_slope = segment.slope_deg;
    }
  }
}

double GaitSimulator::duration_s() const { return static_cast<double>(strides_.size()) * scenario_.subject.stride_s; }

const GaitSimulator::Stride& GaitSimulator::stride_at(double t_s, double& u) const {
  const double stride_s = scenario_.subject.stride_s;
  const auto index =
      static_cast<std::size_t>(std::clamp(std::floor(t_s / stride_s), 0.0, static_cast<double>(strides_.size() - 1)));
  u = (t_s - strides_[index].start_s) / stride_s;
  return strides_[index];
}

KinematicState GaitSimulator::state_at(double t_s) const {
  const SubjectParameters& subject = scenario_.subject;
  double u = 0.0;
  const Stride& stride = stride_at(t_s, u);
  const double rate = 1.0 / subject.stride_s;  // du/dt
  const double sf = subject.stance_fraction;

  // Shank angle: the arriving mode's curve, blended in over a transition stride.
  const CurvePoint from = mode_angle(stride.from, stride.from_slope_deg, u, subject.angle_scale);
  const CurvePoint to = mode_angle(stride.to, stride.to_slope_deg, u, subject.angle_scale);
  CurvePoint angle = to;
  if (stride.from != stride.to || stride.from_slope_deg != stride.to_slope_deg) {
    const CurvePoint w = minimum_jerk_step(u);
    angle = {from.value + w.value * (to.value - from.value),
             from.first + w.value * (to.first - from.first) + w.first * (to.value - from.value),
             from.second + w.value * (to.second - from.second) + 2.0 * w.first * (to.first - from.first) +
                 w.second * (to.value - from.value)};
  }

  // Ankle: roll-over in stance, then swing with clearance (and rise on stairs).
  const AnkleShape shape = average(ankle_shape(stride.from, stride.from_slope_deg, subject),
                                   ankle_shape(stride.to, stride.to_slope_deg, subject));
  const CurvePoint roll = step_over(u, 0.0, sf);
  const CurvePoint swing = step_over(u, sf, 1.0);
  const CurvePoint lift = bump_over(u, sf, 1.0);
  const double forward = shape.displacement_m - shape.rollover_m;

  KinematicState s;
  s.angle_rad = angle.value;
  s.angular_rate_radps = angle.first * rate;
  s.angular_acceleration_radps2 = angle.second * rate * rate;
  s.ankle_m = {stride.ankle_start_m[0] + shape.rollover_m * roll.value + forward * swing.value,
               stride.ankle_start_m[1] + shape.rise_m * swing.value + shape.clearance_m * lift.value};
  s.ankle_velocity_mps = {(shape.rollover_m * roll.first + forward * swing.first) * rate,
                          (shape.rise_m * swing.first + shape.clearance_m * lift.first) * rate};
  s.ankle_acceleration_mps2 = {(shape.rollover_m * roll.second + forward * swing.second) * rate * rate,
                               (shape.rise_m * swing.second + shape.clearance_m * lift.second) * rate * rate};
  s.mode = stride.to;
  s.slope_deg = slope_label(stride.to, stride.to_slope_deg);
  s.phase_percent = stride.to == ModeLabel::NotWalking ? kNaN : phase_label(u, sf);
  s.in_stance = stride.to == ModeLabel::NotWalking || u < sf;
  s.stride_fraction = u;
  return s;
}

std::array<double, 2> GaitSimulator::sensor_position_m(double t_s) const {
  const KinematicState s = state_at(t_s);
  const double c = std::cos(s.angle_rad);
  const double sn = std::sin(s.angle_rad);
  const double rx = scenario_.sensor.anterior_offset_m;
  const double ry = scenario_.sensor.height_above_ankle_m;
  return {s.ankle_m[0] + c * rx - sn * ry, s.ankle_m[1] + sn * rx + c * ry};
}

std::pair<Vec3, Vec3> GaitSimulator::ideal_imu(double t_s) const { return imu_of(state_at(t_s)); }

std::pair<Vec3, Vec3> GaitSimulator::imu_of(const KinematicState& s) const {
  const double c = std::cos(s.angle_rad);
  const double sn = std::sin(s.angle_rad);
  const double rx = scenario_.sensor.anterior_offset_m;
  const double ry = scenario_.sensor.height_above_ankle_m;
  // f = Rᵀ (p̈_ankle − g) + φ̈ J r − φ̇² r, with g = (0, −9.81) and J r = (−r_y, r_x).
  const double ax = s.ankle_acceleration_mps2[0];
  const double ay = s.ankle_acceleration_mps2[1] + kGravityMps2;
  const double rate = s.angular_rate_radps;
  const double accel = s.angular_acceleration_radps2;
  const Vec3 specific_force{c * ax + sn * ay - accel * ry - rate * rate * rx,
                            -sn * ax + c * ay + accel * rx - rate * rate * ry, 0.0};
  const Vec3 angular_rate{0.0, 0.0, rate};
  return {apply(misalignment_, specific_force), apply(misalignment_, angular_rate)};
}

io::Recording GaitSimulator::simulate() const {
  const SensorParameters& sensor = scenario_.sensor;
  std::mt19937_64 rng(scenario_.seed);
  std::normal_distribution<double> acc_noise(0.0, sensor.acc_noise_mps2);
  std::normal_distribution<double> gyro_noise(0.0, sensor.gyro_noise_radps);
  std::normal_distribution<double> force_noise(0.0, 3.0);

  io::Recording r;
  r.metadata = {scenario_.side + "_shank",
                scenario_.side,
                scenario_.subject_id,
                scenario_.sample_rate_hz,
                "gait-sim seed " + std::to_string(scenario_.seed),
                MountingConfig{}};
  const auto count = static_cast<std::size_t>(duration_s() * scenario_.sample_rate_hz);
  const double sf = scenario_.subject.stance_fraction;
  for (std::size_t n = 0; n < count; ++n) {
    const double t = static_cast<double>(n) / scenario_.sample_rate_hz;
    const KinematicState truth = state_at(t);
    auto [acc, gyro] = imu_of(truth);
    for (std::size_t i = 0; i < 3; ++i) {
      acc[i] =
          std::clamp(acc[i] + sensor.acc_bias_mps2[i] + acc_noise(rng), -sensor.acc_range_mps2, sensor.acc_range_mps2);
      gyro[i] = std::clamp(gyro[i] + sensor.gyro_bias_radps[i] + gyro_noise(rng), -sensor.gyro_range_radps,
                           sensor.gyro_range_radps);
    }
    r.time_s.push_back(t);
    r.acc_mps2.push_back(acc);
    r.gyro_radps.push_back(gyro);

    // Foot force sensors: heel, then ball, then toe carry the load in stance.
    // Loads rise within 3 % of stance at heel strike and fall within 5 % at
    // toe-off, as force sensors under a shoe do; in between they hand over
    // smoothly (all pieces are minimum-jerk steps, so F_sum stays smooth).
    const double u = truth.stride_fraction;
    const bool standing = truth.mode == ModeLabel::NotWalking;
    const auto load = [&](double peak, double rise_start, double rise_span, double fall_start, double fall_span,
                          double standing_load) {
      if (standing) {
        return standing_load;
      }
      if (!truth.in_stance) {
        return 0.0;
      }
      const double on = minimum_jerk_step((u - rise_start * sf) / (rise_span * sf)).value;
      const double off = minimum_jerk_step((u - fall_start * sf) / (fall_span * sf)).value;
      return peak * on * (1.0 - off);
    };
    const double heel = load(600.0, 0.0, 0.03, 0.30, 0.30, 350.0);
    const double ball = load(700.0, 0.10, 0.20, 0.90, 0.08, 300.0);
    const double toe = load(400.0, 0.40, 0.20, 0.95, 0.05, 100.0);
    r.heel_force.push_back(std::max(0.0, heel + force_noise(rng)));
    r.ball_force.push_back(std::max(0.0, ball + force_noise(rng)));
    r.toe_force.push_back(std::max(0.0, toe + force_noise(rng)));

    r.phase_percent.push_back(truth.phase_percent);
    r.slope_deg.push_back(truth.slope_deg);
    r.mode.push_back(truth.mode);
  }
  if (scenario_.button.enabled) {
    r.button = button_presses(count);
  }
  return r;
}

std::vector<io::ModeLabel> GaitSimulator::button_presses(std::size_t samples) const {
  const ButtonParameters& b = scenario_.button;
  std::mt19937_64 rng(scenario_.seed ^ 0x9e3779b97f4a7c15ULL);  // its own stream: IMU noise does not depend on it
  std::normal_distribution<double> delay_s(b.mean_delay_s, b.delay_std_s);
  std::vector<io::ModeLabel> presses(samples, ModeLabel::Unlabelled);
  ModeLabel pressed = ModeLabel::Unlabelled;
  for (const Stride& stride : strides_) {
    if (!io::is_gait_mode(stride.to) || stride.to == pressed) {
      continue;
    }
    const double t = stride.start_s + std::clamp(delay_s(rng), -b.max_delay_s, b.max_delay_s);
    const auto index = static_cast<std::size_t>(
        std::clamp(std::lround(t * scenario_.sample_rate_hz), 0L, static_cast<long>(samples) - 1));
    presses[index] = stride.to;
    pressed = stride.to;
  }
  return presses;
}

}  // namespace gaitdds::core::sim
