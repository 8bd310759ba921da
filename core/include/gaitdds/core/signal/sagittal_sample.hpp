#pragma once

namespace gaitdds::core::signal {

// The three sagittal-plane inputs of the method (paper II.A), already in the
// shank convention of docs/conventions.md.
struct SagittalSample {
  double acc_long_mps2 = 0.0;  // specific force along the shank long axis, + toward the knee
  double acc_ap_mps2 = 0.0;    // specific force along the anterior axis, + forward
  double gyro_ml_radps = 0.0;  // angular rate about the subject's right axis, + foot swinging forward

  [[nodiscard]] bool is_finite() const;
};

}  // namespace gaitdds::core::signal
