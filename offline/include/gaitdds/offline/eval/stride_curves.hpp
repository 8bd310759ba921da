#pragma once

#include <cstddef>
#include <span>
#include <vector>
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::eval {

// Mid-swing peaks of the sagittal shank angular rate (positive = foot swinging
// forward): the largest local maximum above threshold_radps within every
// min_separation_s. Needs no foot sensor, so it segments real and simulated
// shank data alike.
[[nodiscard]] std::vector<std::size_t> find_midswing_peaks(std::span<const double> rate_radps, double sample_rate_hz,
                                                           double threshold_radps = 1.5, double min_separation_s = 0.5);

struct StrideCurves {
  std::size_t strides = 0;
  double mean_stride_s = 0.0;
  std::vector<std::vector<double>> mean;  // [channel][point], point 0 and last = mid-swing peaks
};

// Averages channels over strides normalised to `points` samples from one
// mid-swing peak to the next, skipping strides of implausible duration or
// with a NaN in them.
class StrideAverager {
 public:
  explicit StrideAverager(std::size_t channels, std::size_t points = 101, double min_stride_s = 0.6,
                          double max_stride_s = 1.8);

  // One continuous stretch: every channel has the same length, peaks index into it.
  void add(const std::vector<std::span<const double>>& channels, std::span<const std::size_t> peaks,
           double sample_rate_hz);

  [[nodiscard]] StrideCurves result() const;

 private:
  std::size_t points_;
  double min_stride_s_, max_stride_s_;
  std::vector<std::vector<double>> sum_;
  std::size_t strides_ = 0;
  double duration_sum_s_ = 0.0;
};

struct CurveComparison {
  double correlation = 0.0;      // Pearson, over the normalised stride
  double amplitude_ratio = 0.0;  // peak-to-peak of candidate / peak-to-peak of reference
};
[[nodiscard]] CurveComparison compare_curves(std::span<const double> candidate, std::span<const double> reference);

}  // namespace gaitdds::offline::eval
