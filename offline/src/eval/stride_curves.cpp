#include "gaitdds/offline/eval/stride_curves.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gaitdds::offline::eval {

std::vector<std::size_t> find_midswing_peaks(std::span<const double> rate_radps, double sample_rate_hz,
                                             double threshold_radps, double min_separation_s) {
  const auto separation = static_cast<std::size_t>(std::max(1.0, min_separation_s * sample_rate_hz));
  std::vector<std::size_t> peaks;
  for (std::size_t i = 1; i + 1 < rate_radps.size(); ++i) {
    const double v = rate_radps[i];
    if (!(v > threshold_radps && v >= rate_radps[i - 1] && v > rate_radps[i + 1])) {
      continue;
    }
    if (!peaks.empty() && i - peaks.back() < separation) {
      if (v > rate_radps[peaks.back()]) {
        peaks.back() = i;
      }
    } else {
      peaks.push_back(i);
    }
  }
  return peaks;
}

StrideAverager::StrideAverager(std::size_t channels, std::size_t points, double min_stride_s, double max_stride_s)
    : points_(points),
      min_stride_s_(min_stride_s),
      max_stride_s_(max_stride_s),
      sum_(channels, std::vector<double>(points, 0.0)) {
  if (points < 2) {
    throw std::invalid_argument("StrideAverager: needs at least 2 points per stride");
  }
}

void StrideAverager::add(const std::vector<std::span<const double>>& channels, std::span<const std::size_t> peaks,
                         double sample_rate_hz) {
  if (channels.size() != sum_.size()) {
    throw std::invalid_argument("StrideAverager::add: wrong number of channels");
  }
  for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
    const std::size_t begin = peaks[k];
    const std::size_t end = peaks[k + 1];
    const double duration_s = static_cast<double>(end - begin) / sample_rate_hz;
    if (duration_s < min_stride_s_ || duration_s > max_stride_s_) {
      continue;
    }
    std::vector<std::vector<double>> stride(channels.size(), std::vector<double>(points_));
    bool finite = true;
    for (std::size_t c = 0; c < channels.size() && finite; ++c) {
      if (end >= channels[c].size()) {
        throw std::invalid_argument("StrideAverager::add: peak beyond the end of a channel");
      }
      for (std::size_t p = 0; p < points_; ++p) {
        const double position = static_cast<double>(begin) + static_cast<double>(end - begin) * static_cast<double>(p) /
                                                                 static_cast<double>(points_ - 1);
        const auto i = std::min(static_cast<std::size_t>(position), end - 1);
        const double w = position - static_cast<double>(i);
        stride[c][p] = (1.0 - w) * channels[c][i] + w * channels[c][i + 1];
        finite = finite && std::isfinite(stride[c][p]);
      }
    }
    if (!finite) {
      continue;
    }
    for (std::size_t c = 0; c < channels.size(); ++c) {
      for (std::size_t p = 0; p < points_; ++p) {
        sum_[c][p] += stride[c][p];
      }
    }
    ++strides_;
    duration_sum_s_ += duration_s;
  }
}

StrideCurves StrideAverager::result() const {
  StrideCurves curves;
  curves.strides = strides_;
  if (strides_ == 0) {
    return curves;
  }
  curves.mean_stride_s = duration_sum_s_ / static_cast<double>(strides_);
  for (const auto& channel : sum_) {
    std::vector<double> mean(channel.size());
    std::transform(channel.begin(), channel.end(), mean.begin(),
                   [&](double s) { return s / static_cast<double>(strides_); });
    curves.mean.push_back(std::move(mean));
  }
  return curves;
}

CurveComparison compare_curves(std::span<const double> candidate, std::span<const double> reference) {
  if (candidate.size() != reference.size() || candidate.size() < 2) {
    throw std::invalid_argument("compare_curves: curves must have the same length (≥ 2)");
  }
  const auto n = static_cast<double>(candidate.size());
  double mean_c = 0.0;
  double mean_r = 0.0;
  for (std::size_t i = 0; i < candidate.size(); ++i) {
    mean_c += candidate[i] / n;
    mean_r += reference[i] / n;
  }
  double cov = 0.0;
  double var_c = 0.0;
  double var_r = 0.0;
  for (std::size_t i = 0; i < candidate.size(); ++i) {
    cov += (candidate[i] - mean_c) * (reference[i] - mean_r);
    var_c += (candidate[i] - mean_c) * (candidate[i] - mean_c);
    var_r += (reference[i] - mean_r) * (reference[i] - mean_r);
  }
  const auto [c_min, c_max] = std::minmax_element(candidate.begin(), candidate.end());
  const auto [r_min, r_max] = std::minmax_element(reference.begin(), reference.end());
  CurveComparison result;
  result.correlation = var_c > 0.0 && var_r > 0.0 ? cov / std::sqrt(var_c * var_r) : 0.0;
  result.amplitude_ratio = *r_max > *r_min ? (*c_max - *c_min) / (*r_max - *r_min) : 0.0;
  return result;
}

}  // namespace gaitdds::offline::eval
