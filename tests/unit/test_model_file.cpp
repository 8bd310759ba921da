#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "gaitdds/core/io/crc32.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/model/predictor.hpp"
#include "test_support.hpp"

using namespace gaitdds::core;
using namespace gaitdds::core::model;
namespace fs = std::filesystem;

namespace {

Model small_estimator() {
  Model m;
  m.model_id = "test-estimator";
  m.kind = ModelKind::Estimator;
  m.features.window_length_samples = 4;
  m.network = nn::Mlp<float>(nn::Architecture{24, {{16, nn::Activation::Relu}, {3, nn::Activation::Linear}}});
  m.network.initialize_glorot_uniform(7);
  m.network.layers()[0].bias.setConstant(0.25F);
  m.output_names = {"phase_x", "phase_y", "slope_deg"};
  m.scaling = OutputScaling{{0.0, 0.0, 1.5}, {0.7, 0.7, 18.25}};
  m.training.data = {"sim/subject-01.csv", "sim/subject-02.csv"};
  m.training.seed = 42;
  m.training.epochs_run = 12;
  m.training.best_epoch = 8;
  m.training.train_loss = 0.0123;
  m.training.validation_loss = 0.0456;
  m.training.created_utc = "2026-12-13T09:00:00Z";
  return m;
}

class ModelFileTest : public gaitdds::test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    good_ = dir_ / "good.model";
    save_model(small_estimator(), good_);
  }

  std::string read(const fs::path& p) const {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // A copy of the good file with one header text replaced by another of the same length.
  fs::path with_header_edit(const std::string& name, const std::string& from, const std::string& to) const {
    std::string bytes = read(good_);
    const auto at = bytes.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    EXPECT_EQ(from.size(), to.size());
    bytes.replace(at, from.size(), to);
    return write(name, bytes);
  }
  std::string load_error(const fs::path& p) const {
    try {
      (void)load_model(p);
    } catch (const ModelFileError& e) {
      return e.what();
    }
    return "loaded";
  }

  fs::path good_;
};

const auto expect_mentions = gaitdds::test::expect_one_line_mentioning;

}  // namespace

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(io::crc32(std::as_bytes(std::span(check.data(), check.size()))), 0xCBF43926U);
  const auto bytes = std::as_bytes(std::span(check.data(), check.size()));
  EXPECT_EQ(io::crc32(bytes.subspan(4), io::crc32(bytes.first(4))), 0xCBF43926U);
}

TEST_F(ModelFileTest, RoundTripKeepsEverythingAndTheWeightsBitForBit) {
  const Model original = small_estimator();
  const Model loaded = load_model(good_);
  EXPECT_EQ(loaded.model_id, original.model_id);
  EXPECT_EQ(loaded.kind, original.kind);
  EXPECT_EQ(loaded.features, original.features);
  EXPECT_EQ(loaded.network.architecture(), original.network.architecture());
  EXPECT_EQ(loaded.output_names, original.output_names);
  EXPECT_EQ(loaded.scaling.mean, original.scaling.mean);
  EXPECT_EQ(loaded.scaling.std, original.scaling.std);
  EXPECT_EQ(loaded.training.data, original.training.data);
  EXPECT_EQ(loaded.training.seed, 42U);
  EXPECT_EQ(loaded.training.best_epoch, 8U);
  EXPECT_EQ(loaded.training.validation_loss, 0.0456);
  EXPECT_EQ(loaded.training.options.batch_size, original.training.options.batch_size);
  for (std::size_t l = 0; l < original.network.layers().size(); ++l) {
    const auto& a = original.network.layers()[l];
    const auto& b = loaded.network.layers()[l];
    EXPECT_EQ(
        std::memcmp(a.weights.data(), b.weights.data(), sizeof(float) * static_cast<std::size_t>(a.weights.size())), 0);
    EXPECT_EQ(a.bias, b.bias);
  }
  EXPECT_FALSE(fs::exists(good_.string() + ".partial"));
}

TEST_F(ModelFileTest, WeightDecayIsWrittenOnlyWhenUsedAndReadBack) {
  EXPECT_EQ(read(good_).find("weight_decay"), std::string::npos);  // plain Adam: files as before
  EXPECT_EQ(load_model(good_).training.options.adam.weight_decay, 0.0);
  Model decayed = small_estimator();
  decayed.training.options.adam.weight_decay = 0.004;
  const fs::path path = dir_ / "decayed.model";
  save_model(decayed, path);
  EXPECT_EQ(load_model(path).training.options.adam.weight_decay, 0.004);
}

TEST_F(ModelFileTest, HeaderIsReadableText) {
  const std::string bytes = read(good_);
  EXPECT_EQ(bytes.rfind("GAITDDS-MODEL\nheader_bytes: ", 0), 0U);
  for (const char* field : {"format_version: 1", "kind: estimator", "window_length_samples: 4", "activation: relu",
                            "sample_rate_hz: 200", "crc32: 0x", "seed: 42"}) {
    EXPECT_NE(bytes.find(field), std::string::npos) << field;
  }
}

TEST_F(ModelFileTest, TruncatedWeights) {
  const std::string bytes = read(good_);
  expect_mentions(load_error(write("cut.model", bytes.substr(0, bytes.size() - 10))), "truncated");
}

TEST_F(ModelFileTest, TruncatedHeader) {
  expect_mentions(load_error(write("cut-header.model", read(good_).substr(0, 60))), "truncated");
}

TEST_F(ModelFileTest, TrailingBytes) {
  expect_mentions(load_error(write("long.model", read(good_) + "xyz!")), "trailing bytes");
}

TEST_F(ModelFileTest, ChecksumMismatchWhenOneWeightByteFlips) {
  std::string bytes = read(good_);
  bytes[bytes.size() - 50] = static_cast<char>(bytes[bytes.size() - 50] ^ 0x10);
  const std::string message = load_error(write("flipped.model", bytes));
  expect_mentions(message, "weights.crc32: checksum mismatch");
  expect_mentions(message, "flipped.model");
}

TEST_F(ModelFileTest, WrongShape) {
  expect_mentions(load_error(with_header_edit("shape.model", "units: 16", "units: 17")), "wrong shape");
}

TEST_F(ModelFileTest, UnknownFormatVersion) {
  expect_mentions(load_error(with_header_edit("v7.model", "format_version: 1", "format_version: 7")),
                  "format_version: unknown version 7");
}

TEST_F(ModelFileTest, MissingFieldIsNamed) {
  expect_mentions(load_error(with_header_edit("noid.model", "model_id:", "model_jd:")), "model_id: missing");
  expect_mentions(load_error(with_header_edit("nosr.model", "sample_rate_hz:", "sample_rate_hx:")),
                  "feature_config.sample_rate_hz: missing");
}

TEST_F(ModelFileTest, WrongTypeIsNamed) {
  expect_mentions(load_error(with_header_edit("type.model", "seed: 42", "seed: xy")),
                  "training.seed: has the wrong type");
}

TEST_F(ModelFileTest, UnknownActivationIsNamed) {
  expect_mentions(load_error(with_header_edit("act.model", "activation: relu", "activation: relx")),
                  "architecture.layers[0]");
}

TEST_F(ModelFileTest, WindowThatDoesNotFitTheInputs) {
  expect_mentions(load_error(with_header_edit("window.model", "window_length_samples: 4", "window_length_samples: 5")),
                  "inputs but the feature window gives");
}

TEST_F(ModelFileTest, NotAModelFileAndMissingFile) {
  expect_mentions(load_error(write("text.model", "hello\nworld\n")), "not a gaitdds model file");
  expect_mentions(load_error(dir_ / "absent.model"), "cannot open");
}

TEST_F(ModelFileTest, IncompatibleFeatureConfigurationIsRefusedByName) {
  const Model loaded = load_model(good_);
  signal::FeatureConfig service;
  service.window_length_samples = 4;
  EXPECT_NO_THROW(check_feature_compatibility(loaded, service, good_.string()));
  service.window_length_samples = 60;
  try {
    check_feature_compatibility(loaded, service, good_.string());
    FAIL();
  } catch (const std::invalid_argument& e) {
    expect_mentions(e.what(), "window_length_samples");
  }
  service.window_length_samples = 4;
  service.sample_rate_hz = 100.0;
  EXPECT_THROW(check_feature_compatibility(loaded, service, good_.string()), std::invalid_argument);
}

TEST_F(ModelFileTest, RefusesToSaveAnInconsistentModel) {
  Model m = small_estimator();
  m.network.layers()[1].weights(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(save_model(m, dir_ / "nan.model"), ModelFileError);
  m = small_estimator();
  m.output_names.pop_back();
  EXPECT_THROW(save_model(m, dir_ / "names.model"), ModelFileError);
  m = small_estimator();
  m.kind = ModelKind::Classifier;  // but no softmax
  EXPECT_THROW(save_model(m, dir_ / "kind.model"), ModelFileError);
}

TEST(Predictor, SingleSampleMatchesBatchAndUndoesOutputScaling) {
  const Model m = small_estimator();
  SingleSamplePredictor predictor(m);
  const nn::MatrixX<float> inputs = nn::MatrixX<float>::Random(24, 20);
  const nn::MatrixX<float> batch = predict_batch(m, inputs);
  const nn::MatrixX<float> raw = m.network.forward(inputs);
  for (Eigen::Index c = 0; c < inputs.cols(); ++c) {
    const auto out = predictor.predict(std::span<const float>(inputs.col(c).data(), 24));
    ASSERT_EQ(out.size(), 3U);
    for (Eigen::Index r = 0; r < 3; ++r) {
      EXPECT_NEAR(out[static_cast<std::size_t>(r)], batch(r, c), 1e-5F * std::max(1.0F, std::abs(batch(r, c))));
    }
    EXPECT_NEAR(batch(2, c), raw(2, c) * 18.25F + 1.5F, 1e-4F);
  }
  std::vector<float> wrong(23);
  EXPECT_THROW((void)predictor.predict(wrong), std::invalid_argument);
}

TEST(OutputScaling, FitsKnownTargetsOnlyAndRoundTrips) {
  nn::MatrixX<float> targets(2, 4);
  targets << 1, 2, 3, 4, 10, 20, 1000, -1000;
  nn::MatrixX<float> mask = nn::MatrixX<float>::Ones(2, 4);
  mask(1, 2) = 0;
  mask(1, 3) = 0;
  const OutputScaling scaling = OutputScaling::fit(targets, mask);
  EXPECT_NEAR(scaling.mean[0], 2.5, 1e-12);
  EXPECT_NEAR(scaling.mean[1], 15.0, 1e-12);
  EXPECT_NEAR(scaling.std[1], 5.0, 1e-9);
  nn::MatrixX<float> copy = targets;
  scaling.normalize_in_place(copy);
  EXPECT_NEAR(copy(1, 0), -1.0F, 1e-6F);
  scaling.restore_in_place(copy);
  EXPECT_TRUE(copy.isApprox(targets, 1e-6F));
  const nn::MatrixX<float> constant = nn::MatrixX<float>::Constant(1, 5, 3.0F);
  EXPECT_EQ(OutputScaling::fit(constant, {}).std[0], 1.0);
}

namespace {

// A model of this shape with random weights and biases, outputs unscaled.
Model random_model(ModelKind kind, const nn::Architecture& architecture, std::uint64_t seed) {
  Model m;
  m.kind = kind;
  m.network = nn::Mlp<float>(architecture);
  m.network.initialize_glorot_uniform(seed);
  for (auto& layer : m.network.layers()) {
    layer.bias.setRandom();
  }
  m.output_names = kind == ModelKind::Estimator ? std::vector<std::string>{"a", "b", "c"}
                                                : std::vector<std::string>{"LW", "SA", "SD"};
  m.scaling = OutputScaling::identity(3);
  return m;
}

// The single-sample path answers each of `columns` random windows as the batch path does.
void expect_single_sample_matches_batch(const Model& m, Eigen::Index columns) {
  SingleSamplePredictor predictor(m);
  const auto inputs_size = static_cast<Eigen::Index>(m.network.architecture().inputs);
  const nn::MatrixX<float> inputs = nn::MatrixX<float>::Random(inputs_size, columns) * 3.0F;
  const nn::MatrixX<float> batch = predict_batch(m, inputs);
  for (Eigen::Index c = 0; c < inputs.cols(); ++c) {
    const auto out =
        predictor.predict(std::span<const float>(inputs.col(c).data(), static_cast<std::size_t>(inputs.rows())));
    ASSERT_EQ(out.size(), 3U);
    for (Eigen::Index r = 0; r < 3; ++r) {
      ASSERT_NEAR(out[static_cast<std::size_t>(r)], batch(r, c), 1e-5F * std::max(1.0F, std::abs(batch(r, c))));
    }
  }
}

}  // namespace

TEST(Predictor, PaperSizedNetworksMatchTheBatchPathAndEigen) {
  expect_single_sample_matches_batch(random_model(ModelKind::Estimator, nn::Architecture::estimator(), 3), 50);
  expect_single_sample_matches_batch(random_model(ModelKind::Classifier, nn::Architecture::classifier(), 3), 50);
}

TEST(Predictor, HiddenLayersOfAnySizeMatchTheBatchPath) {
  // 229 and 300 units: padded to 240 and 304 for the fast kernel, 300 in two bands of rows.
  for (const auto activation : {nn::Activation::Tanh, nn::Activation::Relu}) {
    const nn::Architecture odd{93,
                               {{229, activation}, {300, activation}, {229, activation}, {3, nn::Activation::Softmax}}};
    expect_single_sample_matches_batch(random_model(ModelKind::Classifier, odd, 5), 40);
  }
}
