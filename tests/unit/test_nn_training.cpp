#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "gaitdds/offline/training/backprop.hpp"
#include "gaitdds/offline/training/trainer.hpp"

using namespace gaitdds::core::nn;
using namespace gaitdds::offline::training;
using MatrixF = MatrixX<float>;

namespace {

// y = (sin 2x0, cos 2x1, x0·x1): smooth, learnable by a small network.
Dataset regression_set(Eigen::Index samples, unsigned seed) {
  std::srand(seed);
  Dataset d;
  d.inputs = MatrixF::Random(2, samples);
  d.targets.resize(3, samples);
  for (Eigen::Index c = 0; c < samples; ++c) {
    const float x0 = d.inputs(0, c);
    const float x1 = d.inputs(1, c);
    d.targets.col(c) << std::sin(2.0F * x0), std::cos(2.0F * x1), x0 * x1;
  }
  return d;
}

// Targets that contradict regression_set's, so that the validation loss is
// best early and then rises as training fits the training set.
Dataset contradicting_validation_set() {
  Dataset validation = regression_set(500, 8);
  validation.targets = -validation.targets;
  return validation;
}

// Three classes by the sign pattern of two inputs.
Dataset classification_set(Eigen::Index samples, unsigned seed) {
  std::srand(seed);
  Dataset d;
  d.inputs = MatrixF::Random(2, samples);
  d.targets = MatrixF::Zero(3, samples);
  for (Eigen::Index c = 0; c < samples; ++c) {
    const int label = d.inputs(0, c) < -0.3F ? 0 : (d.inputs(1, c) > 0.0F ? 1 : 2);
    d.targets(label, c) = 1.0F;
  }
  return d;
}

const Architecture kSmallRegressor{2, {{32, Activation::Relu}, {32, Activation::Relu}, {3, Activation::Linear}}};
const Architecture kSmallClassifier{2, {{32, Activation::Tanh}, {3, Activation::Softmax}}};

TrainingOptions quick_options(LossKind loss) {
  TrainingOptions options;
  options.loss = loss;
  options.batch_size = 64;
  options.max_epochs = 60;
  options.patience = 60;
  options.adam.learning_rate = 3e-3;
  options.seed = 9;
  return options;
}

bool same_weights(const Mlp<float>& a, const Mlp<float>& b) {
  for (std::size_t l = 0; l < a.layers().size(); ++l) {
    const auto& wa = a.layers()[l].weights;
    const auto& wb = b.layers()[l].weights;
    const auto& ba = a.layers()[l].bias;
    const auto& bb = b.layers()[l].bias;
    if (std::memcmp(wa.data(), wb.data(), sizeof(float) * static_cast<std::size_t>(wa.size())) != 0 ||
        std::memcmp(ba.data(), bb.data(), sizeof(float) * static_cast<std::size_t>(ba.size())) != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(NnArchitecture, PaperNetworksHaveTheirShapes) {
  const Architecture estimator = Architecture::estimator();
  EXPECT_EQ(estimator.inputs, 360U);
  EXPECT_EQ(estimator.outputs(), 3U);
  EXPECT_EQ(estimator.layers.size(), 4U);
  EXPECT_EQ(estimator.parameter_count(), 360U * 128 + 128 + 2 * (128 * 128 + 128) + 128 * 3 + 3);
  const Architecture classifier = Architecture::classifier();
  EXPECT_EQ(classifier.layers.size(), 3U);
  EXPECT_EQ(classifier.layers.back().activation, Activation::Softmax);
  EXPECT_EQ(classifier.parameter_count(), 360U * 128 + 128 + 128 * 128 + 128 + 128 * 3 + 3);
  EXPECT_EQ(Architecture::classifier(6).parameter_count(), 6U * 128 + 128 + 128 * 128 + 128 + 128 * 3 + 3);
}

TEST(NnArchitecture, RejectsHiddenSoftmaxAndEmptyLayers) {
  EXPECT_THROW((Architecture{4, {{3, Activation::Softmax}, {2, Activation::Linear}}}.validate()),
               std::invalid_argument);
  EXPECT_THROW((Architecture{4, {{0, Activation::Relu}}}.validate()), std::invalid_argument);
  EXPECT_THROW((Architecture{4, {}}.validate()), std::invalid_argument);
  EXPECT_THROW((Architecture{0, {{2, Activation::Linear}}}.validate()), std::invalid_argument);
  EXPECT_THROW((void)parse_activation("sigmoid"), std::invalid_argument);
  EXPECT_EQ(parse_activation(to_string(Activation::Tanh)), Activation::Tanh);
}

TEST(NnMlp, GlorotUniformStaysInItsLimitWithZeroBiasesAndIsSeeded) {
  Mlp<float> a(Architecture::estimator());
  a.initialize_glorot_uniform(3);
  for (const auto& layer : a.layers()) {
    const double limit = std::sqrt(6.0 / static_cast<double>(layer.weights.rows() + layer.weights.cols()));
    EXPECT_LE(layer.weights.cwiseAbs().maxCoeff(), limit);
    EXPECT_GT(layer.weights.cwiseAbs().maxCoeff(), 0.9 * limit);
    EXPECT_NEAR(layer.weights.mean(), 0.0, 0.05 * limit);
    EXPECT_EQ(layer.bias.cwiseAbs().maxCoeff(), 0.0F);
  }
  Mlp<float> b(Architecture::estimator());
  b.initialize_glorot_uniform(3);
  EXPECT_TRUE(same_weights(a, b));
  b.initialize_glorot_uniform(4);
  EXPECT_FALSE(same_weights(a, b));
}

TEST(NnMlp, SoftmaxOutputsAreProbabilities) {
  Mlp<float> net(Architecture::classifier(6));
  net.initialize_glorot_uniform(1);
  const MatrixF outputs = net.forward(MatrixF::Random(6, 50) * 5.0F);
  for (Eigen::Index c = 0; c < outputs.cols(); ++c) {
    EXPECT_NEAR(outputs.col(c).sum(), 1.0F, 1e-6F);
    EXPECT_GE(outputs.col(c).minCoeff(), 0.0F);
  }
}

TEST(NnAdam, FirstStepMovesEachParameterByTheLearningRate) {
  Mlp<float> net({2, {{2, Activation::Linear}}});
  Gradients<float> g;
  g.weights.push_back((MatrixF(2, 2) << 0.5F, -3.0F, 1e-2F, 7.0F).finished());
  g.bias.push_back((VectorX<float>(2) << -1.0F, 2.0F).finished());
  AdamOptimizer<float> adam(net, AdamOptions{});
  adam.step(net, g);
  // First step, TensorFlow form: Δθ = −lr · sign(g) / (1 + ε / (sqrt(1 − β2) |g|)),
  // i.e. every parameter moves by the learning rate, less the ε share.
  for (Eigen::Index i = 0; i < 4; ++i) {
    const double g_i = g.weights[0].data()[i];
    const double expected = -1e-3 * (g_i > 0 ? 1.0 : -1.0) / (1.0 + 1e-7 / (std::sqrt(1.0 - 0.999) * std::abs(g_i)));
    EXPECT_NEAR(net.layers()[0].weights.data()[i], expected, 1e-8) << "gradient " << g_i;  // float32 rounding
  }
  EXPECT_NEAR(net.layers()[0].bias(0), 1e-3F, 1e-7F);
  EXPECT_NEAR(net.layers()[0].bias(1), -1e-3F, 1e-7F);
  EXPECT_EQ(adam.steps(), 1U);
}

TEST(NnAdam, WeightDecayShrinksTheWeightsNotTheBiasesWithoutAGradient) {
  Mlp<float> net({2, {{2, Activation::Linear}}});
  net.layers()[0].weights << 1.0F, -2.0F, 0.5F, 4.0F;
  net.layers()[0].bias << 3.0F, -1.0F;
  Gradients<float> zero;
  zero.weights.push_back(MatrixF::Zero(2, 2));
  zero.bias.push_back(VectorX<float>::Zero(2));
  AdamOptions options;
  options.learning_rate = 0.01;
  options.weight_decay = 0.1;
  AdamOptimizer<float> adam(net, options);
  adam.step(net, zero);
  adam.step(net, zero);
  const float kept = (1.0F - 0.01F * 0.1F) * (1.0F - 0.01F * 0.1F);  // two steps of 1 − lr·λ
  EXPECT_NEAR(net.layers()[0].weights(0, 0), 1.0F * kept, 1e-6F);
  EXPECT_NEAR(net.layers()[0].weights(1, 1), 4.0F * kept, 1e-6F);
  EXPECT_EQ(net.layers()[0].bias(0), 3.0F);
  EXPECT_EQ(net.layers()[0].bias(1), -1.0F);
}

TEST(NnDropout, DropsAtTheRateRescalesAndNeverTouchesTheOutputLayer) {
  Mlp<float> net({4, {{2000, Activation::Relu}, {3, Activation::Linear}}});
  net.initialize_glorot_uniform(2);
  for (auto& layer : net.layers()) {
    layer.bias.setConstant(1.0F);  // every hidden unit active: ReLU outputs ≥ 1 before dropout
  }
  net.layers()[0].weights.setZero();
  Backpropagation<float> backprop;
  Rng rng(5);
  const MatrixF inputs = MatrixF::Random(4, 10);
  const MatrixF training_outputs = backprop.forward(net, inputs, 0.15, rng);
  const MatrixF inference_outputs = net.forward(inputs);
  // Hidden activations are all exactly 1, so the output differences come from dropout alone.
  EXPECT_FALSE(training_outputs.isApprox(inference_outputs));
  Backpropagation<float> no_dropout;
  EXPECT_TRUE(no_dropout.forward(net, inputs, 0.0, rng).isApprox(inference_outputs));

  // Expected value of an inverted-dropout unit equals the undropped one.
  Mlp<float> probe({1, {{20000, Activation::Relu}, {1, Activation::Linear}}});
  probe.layers()[0].bias.setConstant(1.0F);
  probe.layers()[1].weights.setConstant(1.0F / 20000.0F);
  const MatrixF one = MatrixF::Zero(1, 1);
  const float mean_with_dropout = backprop.forward(probe, one, 0.15, rng)(0, 0);
  EXPECT_NEAR(mean_with_dropout, 1.0F, 0.02F);
}

TEST(NnTraining, LearnsASmoothRegression) {
  const Dataset train = regression_set(4000, 1);
  const Dataset validation = regression_set(1000, 2);
  Mlp<float> net(kSmallRegressor);
  net.initialize_glorot_uniform(1);
  const double before = evaluate_loss(net, LossKind::MaskedMeanSquaredError, validation);
  const TrainingResult result = Trainer(quick_options(LossKind::MaskedMeanSquaredError)).fit(net, train, validation);
  const double after = evaluate_loss(net, LossKind::MaskedMeanSquaredError, validation);
  EXPECT_LT(after, before / 20.0) << "before " << before << " after " << after;
  EXPECT_EQ(after, result.best_validation_loss);
}

TEST(NnTraining, LearnsASeparableClassification) {
  const Dataset train = classification_set(4000, 3);
  const Dataset validation = classification_set(1000, 4);
  Mlp<float> net(kSmallClassifier);
  net.initialize_glorot_uniform(1);
  TrainingOptions options = quick_options(LossKind::CategoricalCrossEntropy);
  options.dropout_rate = 0.15;
  (void)Trainer(options).fit(net, train, validation);
  const MatrixF p = net.forward(validation.inputs);
  int correct = 0;
  for (Eigen::Index c = 0; c < p.cols(); ++c) {
    Eigen::Index predicted = 0;
    Eigen::Index truth = 0;
    p.col(c).maxCoeff(&predicted);
    validation.targets.col(c).maxCoeff(&truth);
    correct += predicted == truth ? 1 : 0;
  }
  EXPECT_GT(correct, 950);
}

TEST(NnTraining, SameSeedSameDataOneThreadGivesTheSameModelBitForBit) {
  const Dataset train = classification_set(2000, 5);
  const Dataset validation = classification_set(500, 6);
  TrainingOptions options = quick_options(LossKind::CategoricalCrossEntropy);
  options.dropout_rate = 0.15;
  options.max_epochs = 5;
  const auto train_once = [&](std::uint64_t seed) {
    Mlp<float> net(kSmallClassifier);
    net.initialize_glorot_uniform(seed);
    options.seed = seed;
    (void)Trainer(options).fit(net, train, validation);
    return net;
  };
  EXPECT_TRUE(same_weights(train_once(21), train_once(21)));
  EXPECT_FALSE(same_weights(train_once(21), train_once(22)));
}

TEST(NnTraining, EarlyStoppingAfterPatienceRestoresTheBestEpoch) {
  // Validation loss is best early and then rises: training must stop `patience` epochs later.
  const Dataset train = regression_set(2000, 7);
  const Dataset validation = contradicting_validation_set();
  TrainingOptions options = quick_options(LossKind::MaskedMeanSquaredError);
  options.patience = 3;
  Mlp<float> net(kSmallRegressor);
  net.initialize_glorot_uniform(1);
  const TrainingResult result = Trainer(options).fit(net, train, validation);
  ASSERT_TRUE(result.early_stopped);
  EXPECT_EQ(result.history.size(), result.best_epoch + options.patience);
  EXPECT_EQ(evaluate_loss(net, LossKind::MaskedMeanSquaredError, validation), result.best_validation_loss);
  for (const auto& epoch : result.history) {
    EXPECT_GE(epoch.validation_loss, result.best_validation_loss);
  }
}

TEST(NnTraining, PatienceZeroTrainsEveryEpochKeepsTheLastAndNeedsNoValidationSet) {
  // A validation set that would stop training early is only logged with
  // patience 0, and without one the loss is NaN.
  const Dataset train = regression_set(2000, 7);
  const Dataset validation = contradicting_validation_set();
  TrainingOptions options = quick_options(LossKind::MaskedMeanSquaredError);
  options.patience = 0;
  options.max_epochs = 6;
  const auto fit = [&](const Dataset& with) {
    Mlp<float> net(kSmallRegressor);
    net.initialize_glorot_uniform(1);
    const TrainingResult result = Trainer(options).fit(net, train, with);
    return std::make_pair(net, result);
  };
  const auto [logged_net, logged] = fit(validation);
  EXPECT_FALSE(logged.early_stopped);
  ASSERT_EQ(logged.history.size(), 6U);
  EXPECT_EQ(logged.best_epoch, 6U);
  EXPECT_EQ(evaluate_loss(logged_net, LossKind::MaskedMeanSquaredError, validation),
            logged.history.back().validation_loss);
  EXPECT_GT(logged.history.back().validation_loss, logged.history.front().validation_loss);

  const auto [blind_net, blind] = fit(Dataset{});
  ASSERT_EQ(blind.history.size(), 6U);
  EXPECT_EQ(blind.best_epoch, 6U);
  EXPECT_TRUE(std::isnan(blind.history.back().validation_loss));
  EXPECT_TRUE(same_weights(blind_net, logged_net));  // the validation set changed nothing but the log

  options.patience = 4;
  Mlp<float> net(kSmallRegressor);
  EXPECT_THROW((void)Trainer(options).fit(net, train, Dataset{}), std::invalid_argument);
}

TEST(NnTraining, AStopRequestEndsTrainingWithTheBestWeightsSoFar) {
  const Dataset train = regression_set(4000, 9);
  const Dataset validation = regression_set(500, 10);
  Mlp<float> net(kSmallRegressor);
  net.initialize_glorot_uniform(1);
  int polls = 0;
  const std::size_t batches_per_epoch = (4000 + 63) / 64;
  const TrainingResult result =
      Trainer(quick_options(LossKind::MaskedMeanSquaredError)).fit(net, train, validation, {}, [&] {
        return ++polls > static_cast<int>(3 * batches_per_epoch + 5);
      });
  EXPECT_TRUE(result.interrupted);
  EXPECT_EQ(result.history.size(), 3U);
  EXPECT_EQ(evaluate_loss(net, LossKind::MaskedMeanSquaredError, validation), result.best_validation_loss);
}

TEST(NnTraining, MaskedSlopeTargetsAreIgnored) {
  Dataset train = regression_set(3000, 11);
  Dataset validation = regression_set(500, 12);
  train.mask = MatrixF::Ones(3, train.targets.cols());
  train.mask.row(2).setZero();
  train.targets.row(2).setConstant(1e3F);  // garbage where unknown
  Mlp<float> net(kSmallRegressor);
  net.initialize_glorot_uniform(1);
  (void)Trainer(quick_options(LossKind::MaskedMeanSquaredError)).fit(net, train, validation);
  const MatrixF outputs = net.forward(validation.inputs);
  // The unknown output never trained, so it stays small instead of chasing 1000.
  EXPECT_LT(outputs.row(2).cwiseAbs().maxCoeff(), 10.0F);
  EXPECT_LT((outputs.row(0) - validation.targets.row(0)).array().square().mean(), 0.05F);
}

TEST(NnTraining, RejectsBadDataAndOptionsWithAReason) {
  Dataset train = regression_set(100, 13);
  const Dataset validation = regression_set(50, 14);
  Mlp<float> net(kSmallRegressor);
  train.targets(1, 7) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW((void)Trainer(quick_options(LossKind::MaskedMeanSquaredError)).fit(net, train, validation),
               std::invalid_argument);
  Mlp<float> wrong_inputs({5, {{3, Activation::Linear}}});
  EXPECT_THROW((void)Trainer(quick_options(LossKind::MaskedMeanSquaredError)).fit(wrong_inputs, validation, validation),
               std::invalid_argument);
  EXPECT_THROW((void)Trainer(quick_options(LossKind::CategoricalCrossEntropy)).fit(net, validation, validation),
               std::invalid_argument);
  TrainingOptions bad = quick_options(LossKind::MaskedMeanSquaredError);
  bad.dropout_rate = 1.0;
  EXPECT_THROW(Trainer{bad}, std::invalid_argument);
  bad = quick_options(LossKind::MaskedMeanSquaredError);
  bad.batch_size = 0;
  EXPECT_THROW(Trainer{bad}, std::invalid_argument);
}
