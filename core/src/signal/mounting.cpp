#include "gaitdds/core/signal/mounting.hpp"

#include <stdexcept>

namespace gaitdds::core::signal {

SignedAxis SignedAxis::parse(std::string_view text) {
  std::string_view rest = text;
  int sign = 1;
  if (!rest.empty() && (rest.front() == '+' || rest.front() == '-')) {
    sign = rest.front() == '-' ? -1 : 1;
    rest.remove_prefix(1);
  }
  if (rest.size() == 1 && rest[0] >= 'x' && rest[0] <= 'z') {
    return SignedAxis{static_cast<std::size_t>(rest[0] - 'x'), sign};
  }
  throw std::invalid_argument("mounting axis '" + std::string(text) + "' is not one of +x -x +y -y +z -z");
}

std::string SignedAxis::to_string() const { return std::string(sign < 0 ? "-" : "+") + static_cast<char>('x' + axis); }

namespace {
// Determinant of the signed permutation matrix whose row i is sign_i · e(axis_i).
int determinant(const std::array<SignedAxis, 3>& axes) {
  const auto a = [&](std::size_t row) { return axes[row].axis; };
  int permutation_sign = 1;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (a(i) > a(j)) {
        permutation_sign = -permutation_sign;
      }
    }
  }
  return permutation_sign * axes[0].sign * axes[1].sign * axes[2].sign;
}
}  // namespace

MountingConfig::MountingConfig(SignedAxis anterior, SignedAxis proximal, SignedAxis right)
    : axes_{anterior, proximal, right} {
  for (const auto& axis : axes_) {
    if (axis.axis > 2 || (axis.sign != 1 && axis.sign != -1)) {
      throw std::invalid_argument("mounting: axis index must be 0..2 and sign ±1");
    }
  }
  if (anterior.axis == proximal.axis || anterior.axis == right.axis || proximal.axis == right.axis) {
    throw std::invalid_argument("mounting: each sensor axis may be used once, got " + describe());
  }
  if (determinant(axes_) != 1) {
    throw std::invalid_argument("mounting: " + describe() +
                                " is a mirror image; a sensor frame is right-handed, so flip the sign of one axis");
  }
}

MountingConfig MountingConfig::from_text(std::string_view anterior, std::string_view proximal, std::string_view right) {
  return MountingConfig(SignedAxis::parse(anterior), SignedAxis::parse(proximal), SignedAxis::parse(right));
}

Vec3 MountingConfig::to_shank_frame(const Vec3& sensor_vector) const {
  Vec3 shank{};
  for (std::size_t i = 0; i < 3; ++i) {
    shank[i] = axes_[i].sign * sensor_vector[axes_[i].axis];
  }
  return shank;
}

Vec3 MountingConfig::to_sensor_frame(const Vec3& shank_vector) const {
  Vec3 sensor{};
  for (std::size_t i = 0; i < 3; ++i) {
    sensor[axes_[i].axis] = axes_[i].sign * shank_vector[i];
  }
  return sensor;
}

SagittalSample MountingConfig::to_sagittal(const Vec3& sensor_acc_mps2, const Vec3& sensor_gyro_radps) const {
  return SagittalSample::from_shank_frame(to_shank_frame(sensor_acc_mps2), to_shank_frame(sensor_gyro_radps));
}

std::string MountingConfig::describe() const {
  return "anterior=" + axes_[0].to_string() + " proximal=" + axes_[1].to_string() + " right=" + axes_[2].to_string();
}

}  // namespace gaitdds::core::signal
