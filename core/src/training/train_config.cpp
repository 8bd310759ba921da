#include "gaitdds/core/training/train_config.hpp"

#include <yaml-cpp/yaml.h>

#include <set>

namespace gaitdds::core::training {

nn::Architecture TrainConfig::architecture() const {
  const std::size_t inputs = features.network_input_size();
  return role == NetworkRole::Estimator ? nn::Architecture::estimator(inputs) : nn::Architecture::classifier(inputs);
}

namespace {

class ConfigReader {
 public:
  ConfigReader(YAML::Node root, std::filesystem::path path) : root_(std::move(root)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw TrainConfigError(path_.string() + ": " + field + ": " + problem);
  }

  template <typename T>
  T required(const std::string& field) const {
    if (!root_[field]) {
      fail(field, "missing");
    }
    return as<T>(field);
  }

  template <typename T>
  void optional(const std::string& field, T& value) const {
    if (root_[field]) {
      value = as<T>(field);
    }
  }

  std::filesystem::path path_field(const std::string& field) const { return resolve(required<std::string>(field)); }

  std::vector<std::filesystem::path> path_list(const std::string& field) const {
    std::vector<std::filesystem::path> paths;
    for (const auto& p : required<std::vector<std::string>>(field)) {
      paths.push_back(resolve(p));
    }
    if (paths.empty()) {
      fail(field, "needs at least one recording");
    }
    return paths;
  }

  std::filesystem::path resolve(const std::string& p) const {
    const std::filesystem::path candidate(p);
    return candidate.is_absolute() ? candidate : path_.parent_path() / candidate;
  }

  void reject_unknown(const std::set<std::string>& known) const {
    for (const auto& entry : root_) {
      const auto key = entry.first.as<std::string>();
      if (!known.contains(key)) {
        fail(key, "unknown field (typo?)");
      }
    }
  }

 private:
  template <typename T>
  T as(const std::string& field) const {
    try {
      return root_[field].as<T>();
    } catch (const YAML::Exception&) {
      fail(field, "has the wrong type (value '" + YAML::Dump(root_[field]) + "')");
    }
  }

  YAML::Node root_;
  std::filesystem::path path_;
};

NetworkRole parse_role(const ConfigReader& reader, const std::string& text) {
  if (text == "estimator") {
    return NetworkRole::Estimator;
  }
  if (text == "classifier") {
    return NetworkRole::Classifier;
  }
  if (text == "baseline") {
    return NetworkRole::Baseline;
  }
  reader.fail("model", "must be estimator, classifier or baseline, got '" + text + "'");
}

}  // namespace

TrainConfig load_train_config(const std::filesystem::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw TrainConfigError(path.string() + ": cannot open training configuration");
  } catch (const YAML::Exception& e) {
    throw TrainConfigError(path.string() + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw TrainConfigError(path.string() + ": must be a YAML mapping of field: value");
  }
  const ConfigReader reader(root, path);
  reader.reject_unknown({"model",
                         "model_id",
                         "output",
                         "log",
                         "train",
                         "validation",
                         "window_length_samples",
                         "sample_rate_hz",
                         "batch_size",
                         "max_epochs",
                         "patience",
                         "dropout_rate",
                         "learning_rate",
                         "beta1",
                         "beta2",
                         "epsilon",
                         "seed",
                         "threads",
                         "normalization_margin_samples",
                         "min_level_walking_s",
                         "skip_near_mode_change"});

  TrainConfig config;
  config.role = parse_role(reader, reader.required<std::string>("model"));
  config.options = config.role == NetworkRole::Estimator ? nn::TrainingOptions::paper_estimator()
                                                         : nn::TrainingOptions::paper_classifier();
  if (config.role == NetworkRole::Baseline) {
    config.features.window_length_samples = 1;
  }
  config.output = reader.path_field("output");
  config.log = config.output;
  config.log += ".train.csv";
  if (root["log"]) {
    config.log = reader.path_field("log");
  }
  config.model_id = config.output.stem().string();
  reader.optional("model_id", config.model_id);
  config.train = reader.path_list("train");
  config.validation = reader.path_list("validation");

  reader.optional("window_length_samples", config.features.window_length_samples);
  reader.optional("sample_rate_hz", config.features.sample_rate_hz);
  nn::TrainingOptions& o = config.options;
  reader.optional("batch_size", o.batch_size);
  reader.optional("max_epochs", o.max_epochs);
  reader.optional("patience", o.patience);
  reader.optional("dropout_rate", o.dropout_rate);
  reader.optional("learning_rate", o.adam.learning_rate);
  reader.optional("beta1", o.adam.beta1);
  reader.optional("beta2", o.adam.beta2);
  reader.optional("epsilon", o.adam.epsilon);
  reader.optional("seed", o.seed);
  reader.optional("threads", o.threads);
  reader.optional("normalization_margin_samples", config.normalization_margin_samples);
  reader.optional("min_level_walking_s", config.min_level_walking_s);
  reader.optional("skip_near_mode_change", config.skip_near_mode_change);
  try {
    config.features.validate();
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw TrainConfigError(path.string() + ": " + e.what());
  }
  if (!(config.min_level_walking_s > 0.0)) {
    reader.fail("min_level_walking_s", "must be > 0");
  }
  return config;
}

}  // namespace gaitdds::core::training
