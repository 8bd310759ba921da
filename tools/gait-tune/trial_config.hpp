#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/tuning/search_space.hpp"

namespace gaitdds::tools::tune {

// The base gait-train configuration of a search (the per-fold form, as
// gait-crossval takes it) and the files derived from it: each trial's, with
// the trial's values in place of the base's, and the best as a gait-train file.
class TrialConfigs {
 public:
  // Throws io::ConfigError naming the file and field: not a per-fold
  // configuration, early stopping (a search trains fixed epochs), fine-tuning.
  explicit TrialConfigs(const std::filesystem::path& base_path);

  [[nodiscard]] const offline::training::TrainConfig& base() const { return base_config_; }
  [[nodiscard]] const std::string& base_text() const { return base_text_; }
  [[nodiscard]] std::string role_name() const;

  // Writes the base with `values` for the space's fields to `path` and loads
  // it as gait-crossval would (throws ConfigError for an invalid combination).
  [[nodiscard]] offline::training::TrainConfig write_trial(const offline::tuning::SearchSpace& space,
                                                           const std::vector<std::string>& values,
                                                           const std::string& model_id,
                                                           const std::filesystem::path& path) const;
  // The same values as a gait-train file that trains `output` on `train`.
  void write_training_file(const offline::tuning::SearchSpace& space, const std::vector<std::string>& values,
                           const std::vector<std::filesystem::path>& train, const std::filesystem::path& path) const;

 private:
  [[nodiscard]] YAML::Node with_values(const offline::tuning::SearchSpace& space,
                                       const std::vector<std::string>& values) const;

  std::filesystem::path base_path_;
  std::string base_text_;
  YAML::Node base_yaml_;
  offline::training::TrainConfig base_config_;
};

}  // namespace gaitdds::tools::tune
