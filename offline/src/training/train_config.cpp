#include "gaitdds/offline/training/train_config.hpp"

#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "gaitdds/core/io/yaml_config.hpp"

namespace gaitdds::offline::training {

nn::Architecture TrainConfig::architecture() const {
  const std::size_t inputs = features.network_input_size();
  nn::Architecture paper =
      role == NetworkRole::Estimator ? nn::Architecture::estimator(inputs) : nn::Architecture::classifier(inputs);
  const nn::LayerSpec output_layer = paper.layers.back();
  nn::LayerSpec hidden_layer = paper.layers.front();
  hidden_layer.units = hidden_units.value_or(hidden_layer.units);
  hidden_layer.activation = hidden_activation.value_or(hidden_layer.activation);
  paper.layers.assign(hidden_layers.value_or(paper.layers.size() - 1), hidden_layer);
  paper.layers.push_back(output_layer);
  return paper;
}

namespace {

NetworkRole parse_role(const io::YamlConfigReader& reader, const std::string& text) {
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

const std::set<std::string> kFields = {"model",
                                       "model_id",
                                       "output",
                                       "log",
                                       "train",
                                       "validation",
                                       "window_length_samples",
                                       "hidden_layers",
                                       "hidden_units",
                                       "hidden_activation",
                                       "weight_decay",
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
                                       "normalization",
                                       "normalization_margin_samples",
                                       "min_level_walking_s",
                                       "skip_near_mode_change",
                                       "balance_modes",
                                       "weight_modes",
                                       "augmentation",
                                       "slope_loss_weight",
                                       "initial_model"};

void read_training_options(const io::YamlConfigReader& reader, nn::TrainingOptions& o) {
  reader.optional("batch_size", o.batch_size);
  reader.optional("max_epochs", o.max_epochs);
  reader.optional("patience", o.patience);
  reader.optional("dropout_rate", o.dropout_rate);
  reader.optional("learning_rate", o.adam.learning_rate);
  reader.optional("beta1", o.adam.beta1);
  reader.optional("beta2", o.adam.beta2);
  reader.optional("epsilon", o.adam.epsilon);
  reader.optional("weight_decay", o.adam.weight_decay);
  reader.optional("seed", o.seed);
  reader.optional("threads", o.threads);
}

void read_data_options(const io::YamlConfigReader& reader, TrainConfig& config) {
  if (reader.has("normalization")) {
    const auto text = reader.required<std::string>("normalization");
    const auto scope = parse_normalization_scope(text);
    if (!scope) {
      reader.fail("normalization", "must be recording or device, got '" + text + "'");
    }
    config.normalization = *scope;
  }
  reader.optional("normalization_margin_samples", config.normalization_margin_samples);
  reader.optional("min_level_walking_s", config.min_level_walking_s);
  reader.optional("skip_near_mode_change", config.skip_near_mode_change);
  reader.optional("balance_modes", config.balance_modes);
  reader.optional("weight_modes", config.weight_modes);
  if (config.balance_modes && config.weight_modes) {
    reader.fail("weight_modes", "cannot be combined with balance_modes: choose one way to even out the modes");
  }
}

void read_augmentation(const io::YamlConfigReader& top, double sample_rate_hz, AugmentationOptions& a) {
  const std::optional<io::YamlConfigReader> section = top.optional_section("augmentation");
  if (!section) {
    return;
  }
  const io::YamlConfigReader& reader = *section;
  reader.reject_unknown({"copies", "rotation_deg", "source_rates_hz", "time_stretch_percent", "seed"});
  a.copies = reader.required<std::size_t>("copies");
  reader.optional("rotation_deg", a.rotation_deg);
  reader.optional("source_rates_hz", a.source_rates_hz);
  reader.optional("time_stretch_percent", a.time_stretch_percent);
  reader.optional("seed", a.seed);
  if (a.copies > 10) {
    reader.fail("copies", "must be 0-10 (each copy adds the whole training set again)");
  }
  if (!(a.rotation_deg >= 0.0 && a.rotation_deg <= 45.0)) {
    reader.fail("rotation_deg", "must be 0-45");
  }
  if (!(a.time_stretch_percent >= 0.0 && a.time_stretch_percent <= 30.0)) {
    reader.fail("time_stretch_percent", "must be 0-30");
  }
  for (const double rate : a.source_rates_hz) {
    if (!(rate >= 10.0 && rate <= sample_rate_hz)) {
      char problem[96];
      std::snprintf(problem, sizeof problem, "each rate must be 10 Hz to the sample rate (%g Hz), got %g",
                    sample_rate_hz, rate);
      reader.fail("source_rates_hz", problem);
    }
  }
}

void read_hidden_layers(const io::YamlConfigReader& reader, TrainConfig& config) {
  if (reader.has("hidden_layers")) {
    config.hidden_layers = reader.required<std::size_t>("hidden_layers");
    if (*config.hidden_layers < 1 || *config.hidden_layers > 8) {
      reader.fail("hidden_layers", "must be 1-8");
    }
  }
  if (reader.has("hidden_units")) {
    config.hidden_units = reader.required<std::size_t>("hidden_units");
    if (*config.hidden_units < 1 || *config.hidden_units > 4096) {
      reader.fail("hidden_units", "must be 1-4096");
    }
  }
  if (reader.has("hidden_activation")) {
    const auto text = reader.required<std::string>("hidden_activation");
    if (text != "relu" && text != "tanh") {
      reader.fail("hidden_activation", "must be relu or tanh, got '" + text + "'");
    }
    config.hidden_activation = nn::parse_activation(text);
  }
}

void read_slope_loss_weight(const io::YamlConfigReader& reader, TrainConfig& config) {
  if (!reader.has("slope_loss_weight")) {
    return;
  }
  if (config.role != NetworkRole::Estimator) {
    reader.fail("slope_loss_weight", "only the estimator has a slope output: leave it out");
  }
  config.slope_loss_weight = reader.required<double>("slope_loss_weight");
  if (!(config.slope_loss_weight > 0.0 && config.slope_loss_weight <= 100.0)) {
    reader.fail("slope_loss_weight", "must be in (0, 100]");
  }
}

}  // namespace

TrainConfig load_train_config(const std::filesystem::path& path, DataChoice data) {
  const io::YamlConfigReader reader = io::YamlConfigReader::load_file(path);
  reader.reject_unknown(kFields);

  TrainConfig config;
  config.role = parse_role(reader, reader.required<std::string>("model"));
  config.options = config.role == NetworkRole::Estimator ? nn::TrainingOptions::paper_estimator()
                                                         : nn::TrainingOptions::paper_classifier();
  if (config.role == NetworkRole::Baseline) {
    config.features.window_length_samples = 1;
  }
  if (data == DataChoice::PerFold) {
    for (const char* field : {"train", "validation", "output", "log"}) {
      if (reader.has(field)) {
        reader.fail(field, "the cross-validation chooses it for each fold: leave it out");
      }
    }
    const char* role = config.role == NetworkRole::Estimator    ? "estimator"
                       : config.role == NetworkRole::Classifier ? "classifier"
                                                                : "baseline";
    config.model_id = std::string(role) + "-crossval";
  } else {
    config.output = reader.path_field("output");
    config.log = config.output;
    config.log += ".train.csv";
    if (reader.has("log")) {
      config.log = reader.path_field("log");
    }
    config.model_id = config.output.stem().string();
    config.train = reader.path_list("train");
  }
  reader.optional("model_id", config.model_id);

  reader.optional("window_length_samples", config.features.window_length_samples);
  reader.optional("sample_rate_hz", config.features.sample_rate_hz);
  read_training_options(reader, config.options);
  const bool early_stopping = config.options.patience > 0;
  if (!early_stopping && !reader.has("max_epochs")) {
    reader.fail("max_epochs", "required with patience: 0 (no early stopping: the number of epochs to train)");
  }
  if (data == DataChoice::FromFile && (early_stopping || reader.has("validation"))) {
    if (!reader.has("validation")) {
      reader.fail("validation", "missing (early stopping needs it; patience: 0 trains max_epochs epochs without it)");
    }
    config.validation = reader.path_list("validation");
  }
  read_data_options(reader, config);
  read_augmentation(reader, config.features.sample_rate_hz, config.augmentation);
  read_hidden_layers(reader, config);
  read_slope_loss_weight(reader, config);
  if (reader.has("initial_model")) {
    config.initial_model = reader.path_field("initial_model");
    for (const char* field : {"hidden_layers", "hidden_units", "hidden_activation"}) {
      if (reader.has(field)) {
        reader.fail(field, "fine-tuning keeps the initial_model's layers: leave it out");
      }
    }
    if (reader.has("slope_loss_weight")) {
      reader.fail("slope_loss_weight",
                  "fine-tuning keeps the initial_model's output scaling, which carries its weight: leave it out");
    }
  }
  try {
    config.features.validate();
    config.options.validate();
  } catch (const std::invalid_argument& e) {
    throw TrainConfigError(path.string() + ": " + e.what());
  }
  if (!(config.min_level_walking_s > 0.0)) {
    reader.fail("min_level_walking_s", "must be > 0");
  }
  return config;
}

}  // namespace gaitdds::offline::training
