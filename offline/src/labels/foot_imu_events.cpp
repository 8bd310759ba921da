#include "gaitdds/offline/labels/foot_imu_events.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gaitdds::offline::labels {

namespace {

struct Swing {
  std::size_t begin, end;  // samples with rate above the swing level: [begin, end)
};

std::vector<Swing> find_swings(std::span<const double> rate, double sample_rate_hz, const FootEventOptions& o) {
  std::vector<Swing> swings;
  const auto merge_gap = static_cast<std::size_t>(o.merge_gap_s * sample_rate_hz);
  for (std::size_t i = 0; i < rate.size();) {
    if (!(rate[i] > o.swing_rate_radps)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < rate.size() && rate[j] > o.swing_rate_radps) {
      ++j;
    }
    if (!swings.empty() && i - swings.back().end < merge_gap) {
      swings.back().end = j;
    } else {
      swings.push_back({i, j});
    }
    i = j;
  }
  const auto min_samples = static_cast<std::size_t>(o.min_swing_s * sample_rate_hz);
  std::erase_if(swings, [&](const Swing& s) { return s.end - s.begin < min_samples; });
  return swings;
}

// Fractional sample where the rate crosses `level` between k and k + 1.
double crossing(std::span<const double> rate, std::size_t k, double level) {
  const double step = rate[k + 1] - rate[k];
  return static_cast<double>(k) + (step != 0.0 ? (level - rate[k]) / step : 0.0);
}

}  // namespace

FootEvents detect_foot_events(std::span<const double> rate, double sample_rate_hz, const FootEventOptions& o) {
  if (std::any_of(rate.begin(), rate.end(), [](double v) { return !std::isfinite(v); })) {
    throw std::invalid_argument("detect_foot_events: NaN or Inf in the angular rate (interpolate lost samples first)");
  }
  FootEvents events;
  const auto search = static_cast<std::size_t>(o.toe_off_search_s * sample_rate_hz);
  for (const Swing& swing : find_swings(rate, sample_rate_hz, o)) {
    const std::size_t lo = swing.begin > search ? swing.begin - search : 0;
    const auto minimum = static_cast<std::size_t>(
        std::min_element(rate.begin() + static_cast<long>(lo), rate.begin() + static_cast<long>(swing.begin) + 1) -
        rate.begin());
    const double half = rate[minimum] / 2.0;
    std::size_t k = minimum;
    while (k + 1 <= swing.begin && !(rate[k] < half && rate[k + 1] >= half)) {
      ++k;
    }
    const double liftoff = k + 1 <= swing.begin ? crossing(rate, k, half) : static_cast<double>(swing.begin);

    const auto peak = static_cast<std::size_t>(
        std::max_element(rate.begin() + static_cast<long>(swing.begin), rate.begin() + static_cast<long>(swing.end)) -
        rate.begin());
    std::size_t z = peak;  // where the swing's rate falls through zero
    while (z + 1 < rate.size() && !(rate[z] >= 0.0 && rate[z + 1] < 0.0)) {
      ++z;
    }
    if (z + 1 >= rate.size()) {
      break;  // the recording ends in this swing: no touchdown, so no event pair
    }
    const std::size_t search_end =
        std::min(rate.size() - 1, z + static_cast<std::size_t>(o.heel_strike_search_s * sample_rate_hz));
    std::size_t q = z;
    while (q < search_end && !(rate[q] >= o.heel_strike_level_radps && rate[q + 1] < o.heel_strike_level_radps)) {
      ++q;
    }
    const double touchdown_s =
        q < search_end ? crossing(rate, q, o.heel_strike_level_radps) / sample_rate_hz + o.touchdown_offset_s
                       : crossing(rate, z, 0.0) / sample_rate_hz + o.flat_landing_offset_s;
    events.liftoff_s.push_back(liftoff / sample_rate_hz + o.liftoff_offset_s);
    events.touchdown_s.push_back(touchdown_s);
  }
  return events;
}

EventMatch match_events(std::span<const double> reference_s, std::span<const double> detected_s, double tolerance_s) {
  EventMatch m;
  std::vector<bool> used(detected_s.size(), false);
  for (std::size_t r = 0; r < reference_s.size(); ++r) {
    const double t = reference_s[r];
    std::size_t best = detected_s.size();
    for (std::size_t k = 0; k < detected_s.size(); ++k) {
      if (!used[k] && std::abs(detected_s[k] - t) <= tolerance_s &&
          (best == detected_s.size() || std::abs(detected_s[k] - t) < std::abs(detected_s[best] - t))) {
        best = k;
      }
    }
    if (best == detected_s.size()) {
      ++m.missed;
      m.missed_references.push_back(r);
      continue;
    }
    used[best] = true;
    m.errors_s.push_back(detected_s[best] - t);
  }
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (!used[k]) {
      m.extra_detections.push_back(k);
    }
  }
  m.extra = m.extra_detections.size();
  return m;
}

std::vector<double> principal_axis_rate(std::span<const signal::Vec3> gyro_radps,
                                        std::span<const double> reference_radps) {
  if (gyro_radps.size() != reference_radps.size() || gyro_radps.empty()) {
    throw std::invalid_argument("principal_axis_rate: need as many reference samples as gyroscope samples, and some");
  }
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  for (const signal::Vec3& g : gyro_radps) {
    const Eigen::Vector3d v(g[0], g[1], g[2]);
    second_moment += v * v.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(second_moment);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);  // eigenvalues ascend
  std::vector<double> rate(gyro_radps.size());
  double agreement = 0.0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    rate[i] = axis[0] * gyro_radps[i][0] + axis[1] * gyro_radps[i][1] + axis[2] * gyro_radps[i][2];
    agreement += rate[i] * reference_radps[i];
  }
  if (agreement < 0.0) {
    for (double& r : rate) {
      r = -r;
    }
  }
  return rate;
}

}  // namespace gaitdds::offline::labels
