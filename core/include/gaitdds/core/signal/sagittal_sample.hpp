#pragma once

namespace gaitdds::core::signal {

// The three sagittal-plane inputs of the method (paper II.A), already in the
// shank convention of docs/conventions.md.
struct SagittalSample {
  double acc_long_mps2 = 0.0;  // specific force along the shank long axis, + toward the knee
  double acc_ap_mps2 = 0.0;    // specific force along the anterior axis, + forward
  double gyro_ml_radps = 0.0;  // angular rate about the subject's right axis, + foot swinging forward

  [[nodiscard]] bool is_finite() const;

  // The sagittal channels of vectors in the shank frame (anterior, proximal,
  // right; docs/conventions.md): the one place that picks them out.
  template <typename Vector>
  [[nodiscard]] static SagittalSample from_shank_frame(const Vector& acc_mps2, const Vector& gyro_radps) {
    return {.acc_long_mps2 = static_cast<double>(acc_mps2[1]),
            .acc_ap_mps2 = static_cast<double>(acc_mps2[0]),
            .gyro_ml_radps = static_cast<double>(gyro_radps[2])};
  }
};

}  // namespace gaitdds::core::signal
