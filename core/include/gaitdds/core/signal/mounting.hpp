#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "gaitdds/core/signal/sagittal_sample.hpp"

namespace gaitdds::core::signal {

using Vec3 = std::array<double, 3>;

// One sensor axis with a sign: "+x", "-y", "z" (= "+z").
struct SignedAxis {
  std::size_t axis = 0;  // 0 = sensor x, 1 = sensor y, 2 = sensor z
  int sign = 1;          // +1 or -1

  // Throws std::invalid_argument quoting the text when it is not [+|-](x|y|z).
  [[nodiscard]] static SignedAxis parse(std::string_view text);
  [[nodiscard]] std::string to_string() const;

  friend bool operator==(const SignedAxis&, const SignedAxis&) = default;
};

// How one IMU sits on the shank: for each axis of the shank frame
// (docs/conventions.md: anterior, proximal, right) the sensor axis that points
// along it. Maps every device, left leg or right, onto one sign convention.
class MountingConfig {
 public:
  // The sensor is mounted with x anterior, y proximal, z to the subject's right.
  MountingConfig() = default;
  // Throws std::invalid_argument if an axis is used twice or the mapping is a
  // mirror image (a real sensor is right-handed, so that is a typo in the config).
  MountingConfig(SignedAxis anterior, SignedAxis proximal, SignedAxis right);
  // Convenience for configuration files, e.g. from_text("-x", "+y", "-z").
  [[nodiscard]] static MountingConfig from_text(std::string_view anterior, std::string_view proximal,
                                                std::string_view right);

  [[nodiscard]] Vec3 to_shank_frame(const Vec3& sensor_vector) const;
  // The inverse: what the sensor measures for a vector given in the shank
  // frame (used by gait-mcu-sim to play a mounted sensor).
  [[nodiscard]] Vec3 to_sensor_frame(const Vec3& shank_vector) const;
  [[nodiscard]] SagittalSample to_sagittal(const Vec3& sensor_acc_mps2, const Vec3& sensor_gyro_radps) const;

  [[nodiscard]] const SignedAxis& anterior() const { return axes_[0]; }
  [[nodiscard]] const SignedAxis& proximal() const { return axes_[1]; }
  [[nodiscard]] const SignedAxis& right() const { return axes_[2]; }
  // "anterior=+x proximal=+y right=+z"
  [[nodiscard]] std::string describe() const;

 private:
  std::array<SignedAxis, 3> axes_{SignedAxis{0, 1}, SignedAxis{1, 1}, SignedAxis{2, 1}};
};

}  // namespace gaitdds::core::signal
