#include "gaitdds/offline/sim/gait_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "gaitdds/offline/sim/smooth_curves.hpp"

namespace gaitdds::offline::sim {

namespace {

using formats::ModeLabel;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kReferenceSlopeDeg = 30.0;  // the stair curves below are drawn for 30°
constexpr double kHeelRiseStart = 0.7;       // heel-off, as a fraction of stance
constexpr std::size_t kNoSegment = static_cast<std::size_t>(-1);

// Sagittal shank angle over one stride in degrees, positive = foot ahead of
// the knee; touchdown at u = 0, liftoff near u = 0.6. Level walking is drawn
// after published mean shank kinematics (from about −42° at toe-off to +28°
// late in swing). The stair curves are HuGaDB's stride-normalised mean
// sagittal angular rate integrated over the stride, placed so that its
// mid-swing peak falls where the earlier hand-drawn curves had it (HuGaDB has
// no touchdown events) and the mean angle is unchanged.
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
  // Integrated from HuGaDB subjects 1, 2, 3, 5 (docs/simulator.md#realism).
  static const PeriodicCurve curve(
      {{0.00, -0.8},  {0.05, 0.6},  {0.10, 2.7},  {0.15, 4.9},   {0.20, 6.5},   {0.25, 6.8},   {0.30, 5.7},
       {0.35, 3.1},   {0.40, -0.5}, {0.45, -5.2}, {0.50, -12.8}, {0.55, -21.5}, {0.60, -26.1}, {0.65, -24.8},
       {0.70, -18.2}, {0.75, -6.7}, {0.80, 0.2},  {0.85, 1.7},   {0.90, -0.2},  {0.95, -1.2}},
      5);
  return curve;
}
const PeriodicCurve& stair_descent_angle_30deg() {
  // Integrated from HuGaDB subjects 1, 2, 3, 5 (docs/simulator.md#realism).
  static const PeriodicCurve curve(
      {{0.00, 14.1},  {0.05, 9.5},   {0.10, 4.2},   {0.15, -0.3},  {0.20, -3.3},  {0.25, -5.2},  {0.30, -7.1},
       {0.35, -9.8},  {0.40, -13.7}, {0.45, -18.5}, {0.50, -24.2}, {0.55, -30.8}, {0.60, -37.0}, {0.65, -39.6},
       {0.70, -35.3}, {0.75, -25.6}, {0.80, -11.3}, {0.85, 2.7},   {0.90, 11.7},  {0.95, 15.5}},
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
  double clearance_m = 0.0;     // ankle height above its stance height in mid-swing
  double rollover_m = 0.0;      // forward travel during stance (heel to toe)
  double heel_rise_m = 0.0;     // the ankle rises with the heel in late stance
};

AnkleShape ankle_shape(ModeLabel mode, double slope_deg, const SubjectParameters& subject) {
  const double stair_rise = 2.0 * subject.stair_going_m * std::tan(slope_deg * kDegToRad);
  switch (mode) {
    case ModeLabel::StairAscent:
      return {2.0 * subject.stair_going_m, stair_rise, 0.06, 0.03, 0.03};
    case ModeLabel::StairDescent:
      return {2.0 * subject.stair_going_m, -stair_rise, 0.02, 0.03, 0.03};
    case ModeLabel::NotWalking:
      return {};
    default:
      return {subject.level_stride_length_m, 0.0, 0.02, 0.10, 0.06};
  }
}

AnkleShape average(const AnkleShape& a, const AnkleShape& b) {
  return {0.5 * (a.displacement_m + b.displacement_m), 0.5 * (a.rise_m + b.rise_m),
          0.5 * (a.clearance_m + b.clearance_m), 0.5 * (a.rollover_m + b.rollover_m),
          0.5 * (a.heel_rise_m + b.heel_rise_m)};
}

// A minimum-jerk step over [start, end] of the stride fraction, derivatives per unit u.
CurvePoint step_over(double u, double start, double end) {
  const double span = end - start;
  const CurvePoint s = minimum_jerk_step((u - start) / span);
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

signal::Vec3 apply(const Matrix3& m, const signal::Vec3& v) {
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
    require(s.stride_s == 0.0 || (s.stride_s >= 0.6 && s.stride_s <= 2.0), name + ".stride_s",
            "must be 0 (the subject's) or in [0.6, 2.0]");
    require(std::abs(s.turn_deg) <= 360.0, name + ".turn_deg", "must be within ±360°");
    require(s.turn_deg == 0.0 || s.mode == ModeLabel::LevelWalking || s.mode == ModeLabel::NotWalking,
            name + ".turn_deg", "only level walking (a landing) or standing can turn");
  }
  require(subject.stride_s >= 0.6 && subject.stride_s <= 2.0, "subject.stride_s", "must be in [0.6, 2.0]");
  require(subject.stance_fraction > 0.4 && subject.stance_fraction < 0.8, "subject.stance_fraction",
          "must be in (0.4, 0.8)");
  require(subject.level_stride_length_m > 0.0 && subject.stair_going_m > 0.0, "subject stride lengths", "must be > 0");
  require(subject.angle_scale > 0.0, "subject.angle_scale", "must be > 0");
  require(subject.shank_length_m >= 0.25 && subject.shank_length_m <= 0.6, "subject.shank_length_m",
          "must be in [0.25, 0.6]");
  require(sensor.height_above_ankle_m > 0.0, "sensor.height_above_ankle_m", "must be > 0");
  for (const double m : sensor.misalignment_deg) {
    require(std::abs(m) <= 45.0, "sensor.misalignment_deg", "must be within ±45°");
  }
  require(sensor.acc_range_mps2 > 0.0 && sensor.gyro_range_radps > 0.0, "sensor ranges", "must be > 0");
  require(sample_rate_hz > 0.0, "sample_rate_hz", "must be > 0");
  require(lead_in_s >= 0.0 && lead_in_s <= 10.0, "lead_in_s", "must be in [0, 10]");
  require(button.delay_std_s >= 0.0 && button.max_delay_s >= 0.0, "button delays", "must be >= 0");
  require(side == "left" || side == "right", "side", "must be left or right");
}

GaitSimulator::GaitSimulator(Scenario scenario) : scenario_(std::move(scenario)) {
  scenario_.validate();
  misalignment_ = sensor_axes(scenario_.sensor.misalignment_deg);
  const SubjectParameters& subject = scenario_.subject;
  const auto pace_of = [&](const Segment& s) { return 1.0 / (s.stride_s > 0.0 ? s.stride_s : subject.stride_s); };
  double start_s = 0.0;
  std::array<double, 2> ankle{0.0, 0.0};
  ModeLabel previous = scenario_.segments.front().mode;
  double previous_slope = scenario_.segments.front().slope_deg;
  double rate = pace_of(scenario_.segments.front());
  if (scenario_.lead_in_s > 0.0) {
    previous = ModeLabel::NotWalking;
    const double lead_in_rate = 1.0 / scenario_.lead_in_s;
    strides_.push_back(
        {0.0, previous, previous, previous_slope, previous_slope, ankle, lead_in_rate, lead_in_rate, kNoSegment});
    start_s = scenario_.lead_in_s;
  }
  for (std::size_t index = 0; index < scenario_.segments.size(); ++index) {
    const Segment& segment = scenario_.segments[index];
    const double segment_rate = pace_of(segment);
    const auto count = std::max<long>(1, std::lround(segment.duration_s * segment_rate));
    SegmentSpan span{start_s, 0.0};
    for (long k = 0; k < count; ++k) {
      strides_.push_back(
          {start_s, previous, segment.mode, previous_slope, segment.slope_deg, ankle, rate, segment_rate, index});
      const AnkleShape shape = average(ankle_shape(previous, previous_slope, subject),
                                       ankle_shape(segment.mode, segment.slope_deg, subject));
      ankle[0] += shape.displacement_m;
      ankle[1] += shape.rise_m;
      start_s += duration_of(strides_.back());
      previous = segment.mode;
      previous_slope = segment.slope_deg;
      rate = segment_rate;
    }
    span.duration_s = start_s - span.start_s;
    segment_spans_.push_back(span);
  }
}

double GaitSimulator::duration_s() const { return strides_.back().start_s + duration_of(strides_.back()); }

// With du/dt going from r0 to r1 as a minimum-jerk step over the stride, u
// reaches 1 after 2 / (r0 + r1) seconds (the step's mean is one half).
double GaitSimulator::duration_of(const Stride& stride) { return 2.0 / (stride.start_rate_hz + stride.end_rate_hz); }

GaitSimulator::StrideClock GaitSimulator::clock_of(const Stride& stride, double t_s) {
  const double r0 = stride.start_rate_hz;
  const double r1 = stride.end_rate_hz;
  const double duration = duration_of(stride);
  const double tau = (t_s - stride.start_s) / duration;
  if (r0 == r1) {
    return {tau, r0, 0.0};
  }
  // ∫₀^τ (10x³ − 15x⁴ + 6x⁵) dx = 2.5τ⁴ − 3τ⁵ + τ⁶
  const double integral = tau * tau * tau * tau * (2.5 - 3.0 * tau + tau * tau);
  const CurvePoint step = minimum_jerk_step(tau);
  return {duration * (r0 * tau + (r1 - r0) * integral), r0 + (r1 - r0) * step.value, (r1 - r0) * step.first / duration};
}

const GaitSimulator::Stride& GaitSimulator::stride_at(double t_s) const {
  const auto after = std::upper_bound(strides_.begin(), strides_.end(), t_s,
                                      [](double t, const Stride& stride) { return t < stride.start_s; });
  return after == strides_.begin() ? strides_.front() : *std::prev(after);
}

double GaitSimulator::yaw_rate_at(const Stride& stride, double t_s) const {
  if (stride.segment == kNoSegment) {
    return 0.0;
  }
  const double turn_rad = scenario_.segments[stride.segment].turn_deg * kDegToRad;
  const SegmentSpan& span = segment_spans_[stride.segment];
  if (turn_rad == 0.0 || span.duration_s <= 0.0) {
    return 0.0;
  }
  return turn_rad * minimum_jerk_step((t_s - span.start_s) / span.duration_s).first / span.duration_s;
}

CurvePoint GaitSimulator::shank_angle(const Stride& stride, double u) const {
  const double angle_scale = scenario_.subject.angle_scale;
  const CurvePoint from = mode_angle(stride.from, stride.from_slope_deg, u, angle_scale);
  const CurvePoint to = mode_angle(stride.to, stride.to_slope_deg, u, angle_scale);
  if (stride.from == stride.to && stride.from_slope_deg == stride.to_slope_deg) {
    return to;
  }
  // The arriving mode's curve, blended in over the transition stride.
  const CurvePoint w = minimum_jerk_step(u);
  return {from.value + w.value * (to.value - from.value),
          from.first + w.value * (to.first - from.first) + w.first * (to.value - from.value),
          from.second + w.value * (to.second - from.second) + 2.0 * w.first * (to.first - from.first) +
              w.second * (to.value - from.value)};
}

namespace {

// Unit vector from the knee to the ankle, n(φ) = (sin φ, −cos φ), and its
// first two derivatives along the stride: d/du and d²/du².
std::array<CurvePoint, 2> knee_to_ankle(const CurvePoint& angle) {
  const double c = std::cos(angle.value);
  const double s = std::sin(angle.value);
  const double w = angle.first;
  const double a = angle.second;
  return {{{s, c * w, -s * w * w + c * a}, {-c, s * w, c * w * w + s * a}}};
}

// Stance: the foot rolls over (the ankle moves forward a little) and the heel
// rises late in stance; x and y with derivatives per unit of u.
std::array<CurvePoint, 2> stance_ankle(const std::array<double, 2>& start_m, const AnkleShape& shape, double u,
                                       double stance_fraction) {
  const CurvePoint roll = step_over(u, 0.0, stance_fraction);
  const CurvePoint heel = step_over(u, kHeelRiseStart * stance_fraction, stance_fraction);
  return {
      {{start_m[0] + shape.rollover_m * roll.value, shape.rollover_m * roll.first, shape.rollover_m * roll.second},
       {start_m[1] + shape.heel_rise_m * heel.value, shape.heel_rise_m * heel.first, shape.heel_rise_m * heel.second}}};
}

// Swing: the knee travels from where it was at liftoff to where the next
// stance puts it (a quintic matching position, velocity and acceleration at
// both ends, lifted for foot clearance) and the ankle hangs from it on the
// shank, so the sensor's acceleration follows from the shank's rotation.
// The shank angle at the three instants the swing depends on.
struct SwingAngles {
  CurvePoint now, liftoff, touchdown;
};

std::array<CurvePoint, 2> swing_ankle(const std::array<double, 2>& start_m, const AnkleShape& shape, double u,
                                      double sf, double shank_m, const SwingAngles& angles) {
  const double span = 1.0 - sf;
  const double tau = (u - sf) / span;
  const std::array<double, 2> liftoff_ankle{start_m[0] + shape.rollover_m, start_m[1] + shape.heel_rise_m};
  const std::array<double, 2> touchdown_ankle{start_m[0] + shape.displacement_m, start_m[1] + shape.rise_m};
  const auto n_liftoff = knee_to_ankle(angles.liftoff);
  const auto n_touchdown = knee_to_ankle(angles.touchdown);
  const auto n_now = knee_to_ankle(angles.now);
  const CurvePoint lift = smooth_bump(tau);
  // Lifting the knee by L·(1 − cos φ) keeps the ankle at its stance height
  // while the shank passes the vertical (the risen heel already gives half
  // its rise); the clearance comes on top.
  const double mean_cos_at_ends = -0.5 * (n_liftoff[1].value + n_touchdown[1].value);
  const double knee_lift_m =
      std::max(0.0, shape.clearance_m - 0.5 * shape.heel_rise_m + shank_m * (1.0 - mean_cos_at_ends));
  std::array<CurvePoint, 2> ankle{};
  for (std::size_t k = 0; k < 2; ++k) {
    // The knee (= ankle − L·n) at both ends, derivatives per unit of τ.
    const CurvePoint start{liftoff_ankle[k] - shank_m * n_liftoff[k].value, -shank_m * n_liftoff[k].first * span,
                           -shank_m * n_liftoff[k].second * span * span};
    const CurvePoint end{touchdown_ankle[k] - shank_m * n_touchdown[k].value, -shank_m * n_touchdown[k].first * span,
                         -shank_m * n_touchdown[k].second * span * span};
    CurvePoint knee = quintic_hermite(tau, start, end);
    if (k == 1) {
      knee = {knee.value + knee_lift_m * lift.value, knee.first + knee_lift_m * lift.first,
              knee.second + knee_lift_m * lift.second};
    }
    ankle[k] = {knee.value + shank_m * n_now[k].value, knee.first / span + shank_m * n_now[k].first,
                knee.second / (span * span) + shank_m * n_now[k].second};
  }
  return ankle;
}

}  // namespace

KinematicState GaitSimulator::state_at(double t_s) const {
  const SubjectParameters& subject = scenario_.subject;
  const Stride& stride = stride_at(t_s);
  const StrideClock clock = clock_of(stride, t_s);
  const double u = clock.u;
  const double sf = subject.stance_fraction;
  const CurvePoint angle = shank_angle(stride, u);

  const AnkleShape shape = average(ankle_shape(stride.from, stride.from_slope_deg, subject),
                                   ankle_shape(stride.to, stride.to_slope_deg, subject));
  const bool standing = stride.to == ModeLabel::NotWalking && stride.from == ModeLabel::NotWalking;
  const std::array<CurvePoint, 2> ankle = u < sf || standing
                                              ? stance_ankle(stride.ankle_start_m, shape, u, sf)
                                              : swing_ankle(stride.ankle_start_m, shape, u, sf, subject.shank_length_m,
                                                            {angle, shank_angle(stride, sf), shank_angle(stride, 1.0)});

  KinematicState s;
  // Chain rule from the stride fraction to time: ẋ = x'·u̇, ẍ = x''·u̇² + x'·ü.
  const auto velocity = [&](const CurvePoint& p) { return p.first * clock.rate; };
  const auto acceleration = [&](const CurvePoint& p) {
    return p.second * clock.rate * clock.rate + p.first * clock.acceleration;
  };
  s.angle_rad = angle.value;
  s.angular_rate_radps = velocity(angle);
  s.angular_acceleration_radps2 = acceleration(angle);
  s.yaw_rate_radps = yaw_rate_at(stride, t_s);
  s.ankle_m = {ankle[0].value, ankle[1].value};
  s.ankle_velocity_mps = {velocity(ankle[0]), velocity(ankle[1])};
  s.ankle_acceleration_mps2 = {acceleration(ankle[0]), acceleration(ankle[1])};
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

std::pair<signal::Vec3, signal::Vec3> GaitSimulator::ideal_imu(double t_s) const { return imu_of(state_at(t_s)); }

std::pair<signal::Vec3, signal::Vec3> GaitSimulator::imu_of(const KinematicState& s) const {
  const double c = std::cos(s.angle_rad);
  const double sn = std::sin(s.angle_rad);
  const double rx = scenario_.sensor.anterior_offset_m;
  const double ry = scenario_.sensor.height_above_ankle_m;
  // f = Rᵀ (p̈_ankle − g) + φ̈ J r − φ̇² r, with g = (0, −9.81) and J r = (−r_y, r_x).
  const double ax = s.ankle_acceleration_mps2[0];
  const double ay = s.ankle_acceleration_mps2[1] + kGravityMps2;
  const double rate = s.angular_rate_radps;
  const double accel = s.angular_acceleration_radps2;
  // A turn is superposed on the planar model: its yaw rate seen in the shank
  // frame, and the centripetal acceleration of the sensor's forward motion.
  const double yaw = s.yaw_rate_radps;
  const double forward_mps = s.ankle_velocity_mps[0] - rate * (c * ry + sn * rx);
  const signal::Vec3 specific_force{c * ax + sn * ay - accel * ry - rate * rate * rx,
                                    -sn * ax + c * ay + accel * rx - rate * rate * ry, -yaw * forward_mps};
  const signal::Vec3 angular_rate{yaw * sn, yaw * c, rate};
  return {apply(misalignment_, specific_force), apply(misalignment_, angular_rate)};
}

formats::Recording GaitSimulator::simulate() const {
  const SensorParameters& sensor = scenario_.sensor;
  std::mt19937_64 rng(scenario_.seed);
  std::normal_distribution<double> acc_noise(0.0, sensor.acc_noise_mps2);
  std::normal_distribution<double> gyro_noise(0.0, sensor.gyro_noise_radps);
  std::normal_distribution<double> force_noise(0.0, 3.0);

  formats::Recording r;
  r.metadata = {scenario_.side + "_shank",
                scenario_.side,
                scenario_.subject_id,
                scenario_.sample_rate_hz,
                "gait-sim seed " + std::to_string(scenario_.seed),
                signal::MountingConfig{}};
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

std::vector<formats::ModeLabel> GaitSimulator::button_presses(std::size_t samples) const {
  const ButtonParameters& b = scenario_.button;
  std::mt19937_64 rng(scenario_.seed ^ 0x9e3779b97f4a7c15ULL);  // its own stream: IMU noise does not depend on it
  std::normal_distribution<double> delay_s(b.mean_delay_s, b.delay_std_s);
  std::vector<formats::ModeLabel> presses(samples, ModeLabel::Unlabelled);
  ModeLabel pressed = ModeLabel::Unlabelled;
  for (const Stride& stride : strides_) {
    if (!formats::is_gait_mode(stride.to) || stride.to == pressed) {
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

}  // namespace gaitdds::offline::sim
