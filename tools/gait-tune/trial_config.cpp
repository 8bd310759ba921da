#include "trial_config.hpp"

#include <fstream>
#include <sstream>

#include "gaitdds/core/io/atomic_file.hpp"

namespace gaitdds::tools::tune {

namespace {

using offline::training::TrainConfigError;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw TrainConfigError(path.string() + ": file: cannot be read");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_yaml(const YAML::Node& node, const std::string& header, const std::filesystem::path& path) {
  core::io::write_file_atomically(path, [&](std::ostream& out) {
    YAML::Emitter emitter;
    emitter << node;
    out << header << emitter.c_str() << '\n';
  });
}

}  // namespace

TrialConfigs::TrialConfigs(const std::filesystem::path& base_path)
    : base_path_(base_path),
      base_text_(read_text(base_path)),
      base_config_(offline::training::load_train_config(base_path, offline::training::DataChoice::PerFold)) {
  base_yaml_ = YAML::Load(base_text_);
  if (base_config_.options.patience != 0) {
    throw TrainConfigError(base_path.string() +
                           ": patience: a search trains a fixed number of epochs on all the other subjects of each "
                           "fold; set patience: 0 (max_epochs can be one of the searched fields)");
  }
  if (!base_config_.initial_model.empty()) {
    throw TrainConfigError(base_path.string() + ": initial_model: a search trains from scratch; leave it out");
  }
}

std::string TrialConfigs::role_name() const {
  switch (base_config_.role) {
    case offline::training::NetworkRole::Estimator:
      return "estimator";
    case offline::training::NetworkRole::Classifier:
      return "classifier";
    case offline::training::NetworkRole::Baseline:
      break;
  }
  return "baseline";
}

YAML::Node TrialConfigs::with_values(const offline::tuning::SearchSpace& space,
                                     const std::vector<std::string>& values) const {
  YAML::Node node = YAML::Clone(base_yaml_);
  for (std::size_t d = 0; d < space.size(); ++d) {
    node[space[d].field] = values.at(d);
  }
  return node;
}

offline::training::TrainConfig TrialConfigs::write_trial(const offline::tuning::SearchSpace& space,
                                                         const std::vector<std::string>& values,
                                                         const std::string& model_id,
                                                         const std::filesystem::path& path) const {
  YAML::Node node = with_values(space, values);
  node["model_id"] = model_id;
  write_yaml(node, "# a gait-tune trial: " + base_path_.filename().string() + " with the searched fields set\n", path);
  return offline::training::load_train_config(path, offline::training::DataChoice::PerFold);
}

void TrialConfigs::write_training_file(const offline::tuning::SearchSpace& space,
                                       const std::vector<std::string>& values,
                                       const std::vector<std::filesystem::path>& train,
                                       const std::filesystem::path& path) const {
  YAML::Node node = with_values(space, values);
  node["output"] = role_name() + ".model";
  for (const auto& p : train) {
    node["train"].push_back(std::filesystem::absolute(p).string());
  }
  write_yaml(node, "# gait-tune's best configuration as a gait-train file: trains on every recording of the search\n",
             path);
}

}  // namespace gaitdds::tools::tune
