#include <gtest/gtest.h>

#include <fstream>

#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/training/train_model.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gaitdds::offline::training;
using gaitdds::core::nn::Activation;
using gaitdds::core::nn::Architecture;

class TrainConfigFile : public gaitdds::test::TempDirTest {
 protected:
  fs::path write(const std::string& text) const {
    const fs::path p = dir_ / "config.yaml";
    std::ofstream(p) << text;
    return p;
  }
  TrainConfig load(const std::string& text) const { return load_train_config(write(text), DataChoice::PerFold); }
  std::string error(const std::string& text) const {
    try {
      (void)load(text);
    } catch (const TrainConfigError& e) {
      return e.what();
    }
    return "loaded";
  }
};

TEST_F(TrainConfigFile, WithoutHiddenLayerFieldsEachRoleTrainsThePapersNetwork) {
  EXPECT_EQ(load("model: estimator\n").architecture(), Architecture::estimator(360));
  EXPECT_EQ(load("model: classifier\n").architecture(), Architecture::classifier(360));
  EXPECT_EQ(load("model: baseline\n").architecture(), Architecture::classifier(6));
  EXPECT_EQ(load("model: classifier\n").options.adam.weight_decay, 0.0);
}

TEST_F(TrainConfigFile, HiddenLayersUnitsAndActivationReplaceThePapersAndKeepTheOutputLayer) {
  const Architecture a = load(
                             "model: estimator\nwindow_length_samples: 40\nhidden_layers: 1\nhidden_units: 64\n"
                             "hidden_activation: tanh\nweight_decay: 0.01\n")
                             .architecture();
  ASSERT_EQ(a.layers.size(), 2U);
  EXPECT_EQ(a.inputs, 240U);
  EXPECT_EQ(a.layers[0].units, 64U);
  EXPECT_EQ(a.layers[0].activation, Activation::Tanh);
  EXPECT_EQ(a.layers[1], Architecture::estimator().layers.back());
  const Architecture deeper = load("model: classifier\nhidden_layers: 4\n").architecture();
  ASSERT_EQ(deeper.layers.size(), 5U);
  EXPECT_EQ(deeper.layers[3].units, 128U);
  EXPECT_EQ(deeper.layers[3].activation, Activation::Tanh);
  EXPECT_EQ(deeper.layers[4].activation, Activation::Softmax);
  EXPECT_EQ(load("model: classifier\nweight_decay: 0.01\n").options.adam.weight_decay, 0.01);
}

TEST_F(TrainConfigFile, BadHiddenLayerFieldsAreOneLineNamingFileAndField) {
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nhidden_layers: 0\n"),
                                            "config.yaml: hidden_layers: must be 1-8");
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nhidden_units: 0\n"), "config.yaml: hidden_units");
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nhidden_activation: softmax\n"),
                                            "config.yaml: hidden_activation");
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nweight_decay: 1.5\n"), "weight_decay");
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nweight_decay: -0.1\n"), "weight_decay");
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\ninitial_model: base.model\nhidden_units: 64\n"),
                                            "config.yaml: hidden_units: fine-tuning keeps the initial_model's layers");
}

TEST_F(TrainConfigFile, SlopeLossWeightIsTheEstimatorsAndBoundedAndNotForFineTuning) {
  EXPECT_EQ(load("model: estimator\n").slope_loss_weight, 1.0);
  EXPECT_EQ(load("model: estimator\nslope_loss_weight: 4\n").slope_loss_weight, 4.0);
  gaitdds::test::expect_one_line_mentioning(error("model: classifier\nslope_loss_weight: 2\n"),
                                            "config.yaml: slope_loss_weight: only the estimator has a slope output");
  gaitdds::test::expect_one_line_mentioning(error("model: estimator\nslope_loss_weight: 0\n"),
                                            "config.yaml: slope_loss_weight: must be in (0, 100]");
  gaitdds::test::expect_one_line_mentioning(error("model: estimator\nslope_loss_weight: 101\n"),
                                            "config.yaml: slope_loss_weight: must be in (0, 100]");
  gaitdds::test::expect_one_line_mentioning(
      error("model: estimator\ninitial_model: base.model\nslope_loss_weight: 2\n"),
      "config.yaml: slope_loss_weight: fine-tuning keeps the initial_model's");
}

TEST_F(TrainConfigFile, SlopeLossWeightNarrowsOnlyTheSlopesOutputScaling) {
  Dataset train;
  constexpr Eigen::Index kSamples = 64;
  train.inputs = MatrixX<float>::Random(360, kSamples);
  train.targets = MatrixX<float>::Random(3, kSamples);
  train.targets.row(2) *= 30.0F;  // degrees
  const auto trained_with = [&](const std::string& weight) {
    return train_model(load("model: estimator\npatience: 0\nmax_epochs: 1\n" + weight), train, Dataset{}).model.scaling;
  };
  const auto plain = trained_with("");
  const auto weighted = trained_with("slope_loss_weight: 4\n");
  EXPECT_EQ(weighted.mean, plain.mean);
  EXPECT_EQ(weighted.std[0], plain.std[0]);
  EXPECT_EQ(weighted.std[1], plain.std[1]);
  EXPECT_DOUBLE_EQ(weighted.std[2], plain.std[2] / 2.0);
}

}  // namespace
