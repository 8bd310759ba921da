#pragma once

#include <cstdint>
#include <optional>

#include "gaitdds/core/signal/feature_config.hpp"
#include "gaitdds/core/signal/iir_filter.hpp"
#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::core::signal {

// The paper's preprocessing (II.C.1–2) for one device, one sample at a time:
// low-pass each sagittal signal, pseudo-integrate each low-passed signal.
//
// Start-up: every filter is set to its steady state for the first valid
// sample, so a recording that starts at rest has no start-up transient.
// Non-finite input (NaN, ±Inf in any channel) is rejected: step() returns
// std::nullopt, the filter state is left as it was, and rejected_samples()
// counts it. Offline tools run this same class over a whole recording.
class FeatureExtractor {
 public:
  explicit FeatureExtractor(const FeatureConfig& config);

  [[nodiscard]] std::optional<FeatureVector> step(const SagittalSample& sample);
  // Forget all history; the next valid sample starts the filters afresh.
  void reset();

  [[nodiscard]] std::uint64_t rejected_samples() const { return rejected_samples_; }

 private:
  void start_at(const SagittalSample& sample);

  IirFilter acc_long_lowpass_;
  IirFilter acc_ap_lowpass_;
  IirFilter gyro_ml_lowpass_;
  IirFilter vel_long_integrator_;
  IirFilter vel_ap_integrator_;
  IirFilter angle_ml_integrator_;
  bool started_ = false;
  std::uint64_t rejected_samples_ = 0;
};

}  // namespace gaitdds::core::signal
