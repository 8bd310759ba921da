#include "gaitdds/offline/training/loss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gaitdds::offline::training {

void check_loss_fits_output(LossKind kind, Activation output_activation) {
  if (kind == LossKind::CategoricalCrossEntropy && output_activation != Activation::Softmax) {
    throw std::invalid_argument("categorical cross-entropy needs a softmax output layer");
  }
  if (kind == LossKind::MaskedMeanSquaredError && output_activation == Activation::Softmax) {
    throw std::invalid_argument("mean squared error on a softmax output is not supported");
  }
}

namespace {

template <typename Scalar>
bool is_known(const Eigen::Ref<const MatrixX<Scalar>>& mask, Eigen::Index r, Eigen::Index c) {
  return mask.size() == 0 || mask(r, c) != Scalar(0);
}

template <typename Scalar>
Scalar safe_log(Scalar p) {
  return std::log(std::max(p, std::numeric_limits<Scalar>::min()));
}

}  // namespace

LossAccumulator::LossAccumulator(LossKind kind, std::size_t outputs)
    : kind_(kind),
      error_sum_(kind == LossKind::MaskedMeanSquaredError ? outputs : 1, 0.0),
      target_count_(error_sum_.size(), 0.0) {}

template <typename Scalar>
void LossAccumulator::add(const MatrixX<Scalar>& outputs, const Eigen::Ref<const MatrixX<Scalar>>& targets,
                          const Eigen::Ref<const MatrixX<Scalar>>& mask) {
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    if (kind_ == LossKind::CategoricalCrossEntropy) {
      const double weight = mask.size() == 0 ? 1.0 : static_cast<double>(mask(0, c));  // a sample weight
      for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
        error_sum_[0] -= weight * static_cast<double>(targets(r, c) * safe_log(outputs(r, c)));
      }
      target_count_[0] += weight;
      continue;
    }
    for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
      if (is_known(mask, r, c)) {
        const double error = static_cast<double>(outputs(r, c) - targets(r, c));
        error_sum_[static_cast<std::size_t>(r)] += error * error;
        target_count_[static_cast<std::size_t>(r)] += 1.0;
      }
    }
  }
}

double LossAccumulator::value() const {
  double loss = 0.0;
  for (std::size_t j = 0; j < error_sum_.size(); ++j) {
    loss += error_sum_[j] / std::max(1.0, target_count_[j]);
  }
  return loss / static_cast<double>(error_sum_.size());
}

template <typename Scalar>
Scalar loss_and_gradient(LossKind kind, Activation output_activation, const MatrixX<Scalar>& outputs,
                         const Eigen::Ref<const MatrixX<Scalar>>& targets,
                         const Eigen::Ref<const MatrixX<Scalar>>& mask,
                         MatrixX<Scalar>& output_pre_activation_gradient) {
  check_loss_fits_output(kind, output_activation);
  LossAccumulator accumulator(kind, static_cast<std::size_t>(outputs.rows()));
  accumulator.add<Scalar>(outputs, targets, mask);
  auto& gradient = output_pre_activation_gradient;

  if (kind == LossKind::CategoricalCrossEntropy) {
    // Softmax and cross-entropy together: dL/dz = (p − t) / batch, or with
    // sample weights w (the mask) w (p − t) / Σw.
    if (mask.size() == 0) {
      gradient = (outputs - targets) / static_cast<Scalar>(outputs.cols());
    } else {
      const Scalar total = std::max(mask.row(0).sum(), std::numeric_limits<Scalar>::min());
      gradient = ((outputs - targets).array().rowwise() * mask.row(0).array()).matrix() / total;
    }
    return static_cast<Scalar>(accumulator.value());
  }

  // dL/dy_rc = 2 (y − t) / (outputs · known targets of output r), 0 where masked.
  std::vector<Scalar> known(static_cast<std::size_t>(outputs.rows()), Scalar(0));
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
      known[static_cast<std::size_t>(r)] += is_known(mask, r, c) ? Scalar(1) : Scalar(0);
    }
  }
  gradient.resize(outputs.rows(), outputs.cols());
  const auto output_count = static_cast<Scalar>(outputs.rows());
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
      const Scalar scale = Scalar(2) / (output_count * std::max(Scalar(1), known[static_cast<std::size_t>(r)]));
      const Scalar dy = is_known(mask, r, c) ? scale * (outputs(r, c) - targets(r, c)) : Scalar(0);
      const Scalar y = outputs(r, c);
      switch (output_activation) {
        case Activation::Relu:
          gradient(r, c) = y > Scalar(0) ? dy : Scalar(0);
          break;
        case Activation::Tanh:
          gradient(r, c) = dy * (Scalar(1) - y * y);
          break;
        default:
          gradient(r, c) = dy;
          break;
      }
    }
  }
  return static_cast<Scalar>(accumulator.value());
}

template void LossAccumulator::add<float>(const MatrixX<float>&, const Eigen::Ref<const MatrixX<float>>&,
                                          const Eigen::Ref<const MatrixX<float>>&);
template void LossAccumulator::add<double>(const MatrixX<double>&, const Eigen::Ref<const MatrixX<double>>&,
                                           const Eigen::Ref<const MatrixX<double>>&);
template float loss_and_gradient<float>(LossKind, Activation, const MatrixX<float>&,
                                        const Eigen::Ref<const MatrixX<float>>&,
                                        const Eigen::Ref<const MatrixX<float>>&, MatrixX<float>&);
template double loss_and_gradient<double>(LossKind, Activation, const MatrixX<double>&,
                                          const Eigen::Ref<const MatrixX<double>>&,
                                          const Eigen::Ref<const MatrixX<double>>&, MatrixX<double>&);

}  // namespace gaitdds::offline::training
