#include "gaitdds/core/model/model.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gaitdds::core::model {

const std::vector<std::string>& required_output_names(ModelKind kind) {
  static const std::vector<std::string> kEstimator{"phase_x", "phase_y", "slope_deg"};
  static const std::vector<std::string> kClassifier{"LW", "SA", "SD"};
  return kind == ModelKind::Estimator ? kEstimator : kClassifier;
}

std::string to_string(ModelKind kind) { return kind == ModelKind::Estimator ? "estimator" : "classifier"; }

ModelKind parse_model_kind(const std::string& text) {
  if (text == "estimator") {
    return ModelKind::Estimator;
  }
  if (text == "classifier") {
    return ModelKind::Classifier;
  }
  throw std::invalid_argument("unknown model kind '" + text + "' (estimator, classifier)");
}

OutputScaling OutputScaling::identity(std::size_t outputs) {
  return OutputScaling{std::vector<double>(outputs, 0.0), std::vector<double>(outputs, 1.0)};
}

OutputScaling OutputScaling::fit(const nn::MatrixX<float>& targets, const nn::MatrixX<float>& mask) {
  OutputScaling scaling = identity(static_cast<std::size_t>(targets.rows()));
  for (Eigen::Index r = 0; r < targets.rows(); ++r) {
    double count = 0.0;
    double sum = 0.0;
    double sum_squares = 0.0;
    for (Eigen::Index c = 0; c < targets.cols(); ++c) {
      if (mask.size() == 0 || mask(r, c) != 0.0F) {
        const double t = targets(r, c);
        count += 1.0;
        sum += t;
        sum_squares += t * t;
      }
    }
    if (count == 0.0) {
      continue;
    }
    const double mean = sum / count;
    const double std = std::sqrt(std::max(0.0, sum_squares / count - mean * mean));
    const auto i = static_cast<std::size_t>(r);
    scaling.mean[i] = mean;
    scaling.std[i] = std < 1e-9 ? 1.0 : std;
  }
  return scaling;
}

void OutputScaling::normalize_in_place(nn::MatrixX<float>& targets) const {
  for (Eigen::Index r = 0; r < targets.rows(); ++r) {
    const auto i = static_cast<std::size_t>(r);
    targets.row(r) = ((targets.row(r).array().cast<double>() - mean[i]) / std[i]).cast<float>().matrix();
  }
}

void OutputScaling::restore_in_place(nn::MatrixX<float>& outputs) const {
  for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
    const auto i = static_cast<std::size_t>(r);
    outputs.row(r) = (outputs.row(r).array().cast<double>() * std[i] + mean[i]).cast<float>().matrix();
  }
}

void Model::validate() const {
  features.validate();
  const nn::Architecture& architecture = network.architecture();
  architecture.validate();
  if (architecture.inputs != features.network_input_size()) {
    throw std::invalid_argument("network takes " + std::to_string(architecture.inputs) +
                                " inputs but the feature window gives " +
                                std::to_string(features.network_input_size()));
  }
  const std::size_t outputs = architecture.outputs();
  if (output_names.size() != outputs || scaling.mean.size() != outputs || scaling.std.size() != outputs) {
    throw std::invalid_argument("network has " + std::to_string(outputs) + " outputs but " +
                                std::to_string(output_names.size()) + " output names and " +
                                std::to_string(scaling.mean.size()) + " scaling entries");
  }
  for (std::size_t i = 0; i < outputs; ++i) {
    if (!std::isfinite(scaling.mean[i]) || !std::isfinite(scaling.std[i]) || scaling.std[i] <= 0.0) {
      throw std::invalid_argument("output scaling of " + output_names[i] + " is not finite with std > 0");
    }
  }
  for (std::size_t l = 0; l < network.layers().size(); ++l) {
    const auto& layer = network.layers()[l];
    if (!layer.weights.allFinite() || !layer.bias.allFinite()) {
      throw std::invalid_argument("layer " + std::to_string(l) + " has NaN or Inf weights");
    }
  }
  const bool softmax = architecture.layers.back().activation == nn::Activation::Softmax;
  if ((kind == ModelKind::Classifier) != softmax) {
    throw std::invalid_argument(to_string(kind) + (softmax ? " must not end in softmax" : " must end in softmax"));
  }
}

nn::MatrixX<float> predict_batch(const Model& model, const Eigen::Ref<const nn::MatrixX<float>>& inputs) {
  BatchPredictor predictor(model);
  return predictor.predict(inputs);
}

const nn::MatrixX<float>& BatchPredictor::predict(const Eigen::Ref<const nn::MatrixX<float>>& inputs) {
  model_.network.forward(inputs, buffers_);
  nn::MatrixX<float>& outputs = buffers_.layer_outputs.back();
  model_.scaling.restore_in_place(outputs);
  return outputs;
}

void check_feature_compatibility(const Model& model, const signal::FeatureConfig& runtime,
                                 const std::string& model_path) {
  const auto mismatch = [&](const char* field, double trained, double used) {
    char values[96];
    std::snprintf(values, sizeof values, " = %.10g, but this configuration uses %.10g", trained, used);
    throw std::invalid_argument("model " + model_path + " was trained with feature_config." + field + values);
  };
  const signal::FeatureConfig& trained = model.features;
  if (trained.sample_rate_hz != runtime.sample_rate_hz) {
    mismatch("sample_rate_hz", trained.sample_rate_hz, runtime.sample_rate_hz);
  }
  if (trained.window_length_samples != runtime.window_length_samples) {
    mismatch("window_length_samples", static_cast<double>(trained.window_length_samples),
             static_cast<double>(runtime.window_length_samples));
  }
  if (trained.lowpass_cutoff_hz != runtime.lowpass_cutoff_hz) {
    mismatch("lowpass_cutoff_hz", trained.lowpass_cutoff_hz, runtime.lowpass_cutoff_hz);
  }
  if (trained.angle_time_constant_s != runtime.angle_time_constant_s) {
    mismatch("angle_time_constant_s", trained.angle_time_constant_s, runtime.angle_time_constant_s);
  }
  if (trained.velocity_time_constant_s != runtime.velocity_time_constant_s) {
    mismatch("velocity_time_constant_s", trained.velocity_time_constant_s, runtime.velocity_time_constant_s);
  }
}

}  // namespace gaitdds::core::model
