// Analytic gradients against central finite differences, in double precision,
// for every activation and both losses (relative error < 1e-4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gaitdds/offline/training/backprop.hpp"
#include "gaitdds/offline/training/loss.hpp"

using namespace gaitdds::core::nn;
using namespace gaitdds::offline::training;
using MatrixD = MatrixX<double>;

namespace {

struct Problem {
  Mlp<double> net;
  MatrixD inputs;
  MatrixD targets;
  MatrixD mask;
  LossKind loss;
};

double loss_of(const Problem& p) {
  Backpropagation<double> backprop;
  Rng rng(0);
  const MatrixD& outputs = backprop.forward(p.net, p.inputs, 0.0, rng);
  MatrixD unused;
  return loss_and_gradient<double>(p.loss, p.net.layers().back().activation, outputs, p.targets, p.mask, unused);
}

// Largest relative error over every weight and bias of the network.
double worst_relative_error(Problem& p) {
  Backpropagation<double> backprop;
  Rng rng(0);
  const MatrixD& outputs = backprop.forward(p.net, p.inputs, 0.0, rng);
  MatrixD output_gradient;
  (void)loss_and_gradient<double>(p.loss, p.net.layers().back().activation, outputs, p.targets, p.mask,
                                  output_gradient);
  const Gradients<double> analytic = backprop.backward(p.net, p.inputs, output_gradient);

  const double step = 1e-6;
  double worst = 0.0;
  const auto check = [&](double& parameter, double analytic_value) {
    const double saved = parameter;
    parameter = saved + step;
    const double plus = loss_of(p);
    parameter = saved - step;
    const double minus = loss_of(p);
    parameter = saved;
    const double numeric = (plus - minus) / (2.0 * step);
    const double scale = std::max({std::abs(numeric), std::abs(analytic_value), 1e-6});
    worst = std::max(worst, std::abs(numeric - analytic_value) / scale);
  };
  for (std::size_t l = 0; l < p.net.layers().size(); ++l) {
    auto& layer = p.net.layers()[l];
    for (Eigen::Index i = 0; i < layer.weights.size(); ++i) {
      check(layer.weights.data()[i], analytic.weights[l].data()[i]);
    }
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) {
      check(layer.bias.data()[i], analytic.bias[l].data()[i]);
    }
  }
  return worst;
}

Problem make_problem(const Architecture& architecture, LossKind loss, std::uint64_t seed) {
  Problem p{Mlp<double>(architecture), MatrixD(), MatrixD(), MatrixD(), loss};
  p.net.initialize_glorot_uniform(seed);
  // Non-zero biases so that every bias gradient is exercised away from zero.
  for (auto& layer : p.net.layers()) {
    layer.bias.setRandom();
    layer.bias *= 0.1;
  }
  const Eigen::Index batch = 7;
  p.inputs = MatrixD::Random(static_cast<Eigen::Index>(architecture.inputs), batch);
  const auto outputs = static_cast<Eigen::Index>(architecture.outputs());
  if (loss == LossKind::CategoricalCrossEntropy) {
    p.targets = MatrixD::Zero(outputs, batch);
    for (Eigen::Index c = 0; c < batch; ++c) {
      p.targets(c % outputs, c) = 1.0;
    }
  } else {
    p.targets = MatrixD::Random(outputs, batch);
  }
  return p;
}

}  // namespace

TEST(NnGradients, ReluHiddenLinearOutputMse) {
  Problem p = make_problem({5, {{8, Activation::Relu}, {6, Activation::Relu}, {3, Activation::Linear}}},
                           LossKind::MaskedMeanSquaredError, 1);
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnGradients, TanhHiddenSoftmaxOutputCrossEntropy) {
  Problem p = make_problem({5, {{8, Activation::Tanh}, {6, Activation::Tanh}, {3, Activation::Softmax}}},
                           LossKind::CategoricalCrossEntropy, 2);
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnGradients, WeightedCrossEntropy) {
  Problem p =
      make_problem({5, {{8, Activation::Tanh}, {3, Activation::Softmax}}}, LossKind::CategoricalCrossEntropy, 7);
  p.mask = MatrixD::Ones(3, p.inputs.cols());
  for (Eigen::Index c = 0; c < p.mask.cols(); ++c) {
    p.mask.col(c).setConstant(0.5 + 0.4 * static_cast<double>(c));  // a sample weight, the same in every row
  }
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnLoss, WeightedCrossEntropyIsTheWeightedMeanAndWeightOneIsTheUnweighted) {
  MatrixD outputs(3, 2), targets = MatrixD::Zero(3, 2);
  outputs << 0.7, 0.2, 0.2, 0.5, 0.1, 0.3;
  targets(0, 0) = targets(1, 1) = 1.0;
  const MatrixD no_mask;
  LossAccumulator unweighted(LossKind::CategoricalCrossEntropy, 3);
  unweighted.add<double>(outputs, targets, no_mask);
  LossAccumulator ones(LossKind::CategoricalCrossEntropy, 3);
  ones.add<double>(outputs, targets, MatrixD::Ones(3, 2));
  EXPECT_DOUBLE_EQ(ones.value(), unweighted.value());
  MatrixD weights(3, 2);
  weights << 3.0, 1.0, 3.0, 1.0, 3.0, 1.0;
  LossAccumulator weighted(LossKind::CategoricalCrossEntropy, 3);
  weighted.add<double>(outputs, targets, weights);
  EXPECT_NEAR(weighted.value(), -(3.0 * std::log(0.7) + 1.0 * std::log(0.5)) / 4.0, 1e-12);
}

TEST(NnGradients, LinearHiddenAndTanhOutputMse) {
  Problem p = make_problem({4, {{5, Activation::Linear}, {2, Activation::Tanh}}}, LossKind::MaskedMeanSquaredError, 3);
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnGradients, ReluOutputMse) {
  Problem p = make_problem({4, {{5, Activation::Tanh}, {3, Activation::Relu}}}, LossKind::MaskedMeanSquaredError, 4);
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnGradients, MaskedMseWithUnknownTargets) {
  Problem p = make_problem(Architecture{6, {{8, Activation::Relu}, {3, Activation::Linear}}},
                           LossKind::MaskedMeanSquaredError, 5);
  p.mask = MatrixD::Ones(3, p.inputs.cols());
  p.mask.row(2).head(5).setZero();  // slope unknown for 5 of 7 samples
  EXPECT_LT(worst_relative_error(p), 1e-4);
}

TEST(NnGradients, AMaskedTargetContributesNothing) {
  Problem p = make_problem(Architecture{6, {{8, Activation::Relu}, {3, Activation::Linear}}},
                           LossKind::MaskedMeanSquaredError, 6);
  p.mask = MatrixD::Ones(3, p.inputs.cols());
  p.mask(2, 0) = 0.0;
  const double before = loss_of(p);
  p.targets(2, 0) = 1e6;  // an absurd value where the target is unknown
  EXPECT_EQ(loss_of(p), before);

  Backpropagation<double> backprop;
  Rng rng(0);
  const MatrixD& outputs = backprop.forward(p.net, p.inputs, 0.0, rng);
  MatrixD gradient;
  (void)loss_and_gradient<double>(p.loss, Activation::Linear, outputs, p.targets, p.mask, gradient);
  EXPECT_EQ(gradient(2, 0), 0.0);
  EXPECT_NE(gradient(1, 0), 0.0);
}

TEST(NnLoss, ChunkedAccumulationEqualsOneBatch) {
  const MatrixD outputs = MatrixD::Random(3, 10);
  const MatrixD targets = MatrixD::Random(3, 10);
  MatrixD mask = MatrixD::Ones(3, 10);
  mask.row(1).tail(4).setZero();
  LossAccumulator whole(LossKind::MaskedMeanSquaredError, 3);
  whole.add<double>(outputs, targets, mask);
  LossAccumulator chunks(LossKind::MaskedMeanSquaredError, 3);
  chunks.add<double>(outputs.leftCols(4), targets.leftCols(4), mask.leftCols(4));
  chunks.add<double>(outputs.rightCols(6), targets.rightCols(6), mask.rightCols(6));
  EXPECT_NEAR(whole.value(), chunks.value(), 1e-15);
}

TEST(NnLoss, UnmaskedMseIsTheOrdinaryMeanSquaredError) {
  const MatrixD outputs = MatrixD::Random(3, 10);
  const MatrixD targets = MatrixD::Random(3, 10);
  LossAccumulator accumulator(LossKind::MaskedMeanSquaredError, 3);
  accumulator.add<double>(outputs, targets, MatrixD());
  EXPECT_NEAR(accumulator.value(), (outputs - targets).array().square().mean(), 1e-15);
}

TEST(NnLoss, CrossEntropyOfAPerfectPredictionIsZeroAndOfAZeroProbabilityIsFinite) {
  MatrixD probabilities(3, 2);
  probabilities << 1, 0, 0, 1, 0, 0;
  MatrixD targets = probabilities;
  LossAccumulator perfect(LossKind::CategoricalCrossEntropy, 3);
  perfect.add<double>(probabilities, targets, MatrixD());
  EXPECT_EQ(perfect.value(), 0.0);
  targets << 0, 0, 1, 1, 0, 0;  // sample 0's true class got probability 0
  LossAccumulator wrong(LossKind::CategoricalCrossEntropy, 3);
  wrong.add<double>(probabilities, targets, MatrixD());
  EXPECT_TRUE(std::isfinite(wrong.value()));
  EXPECT_GT(wrong.value(), 100.0);
}

TEST(NnLoss, RejectsLossesThatDoNotFitTheOutputLayer) {
  EXPECT_THROW(check_loss_fits_output(LossKind::CategoricalCrossEntropy, Activation::Linear), std::invalid_argument);
  EXPECT_THROW(check_loss_fits_output(LossKind::MaskedMeanSquaredError, Activation::Softmax), std::invalid_argument);
}
