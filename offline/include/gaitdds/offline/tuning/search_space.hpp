#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitdds/offline/training/train_config.hpp"

namespace gaitdds::offline::tuning {

// One hyper-parameter the search varies: a gait-train field and its range.
// The search works in the unit interval: `low`..`high` map to 0..1, on a log
// scale when `log_scale`; a choice's options take equal shares of it.
struct Dimension {
  enum class Kind { Real, Integer, Choice };
  std::string field;  // as in a gait-train YAML: learning_rate, hidden_units, ...
  Kind kind = Kind::Real;
  double low = 0.0;
  double high = 1.0;
  bool log_scale = false;
  std::vector<std::string> choices;  // Kind::Choice

  // The field's value (as YAML text) at unit coordinate u in [0, 1].
  [[nodiscard]] std::string value_at(double u) const;
  // The unit coordinate of a value; a value outside the range is clamped to its end.
  [[nodiscard]] double unit_of(const std::string& value) const;
};

using SearchSpace = std::vector<Dimension>;

// The fields a search may vary (each maps to one gait-train field).
[[nodiscard]] const std::vector<std::string>& tunable_fields();

// Window length 20-120 samples, 1-4 hidden layers of 32-256 units, ReLU or
// tanh, learning rate 1e-4-1e-2, batch 256-8192, dropout 0-0.5, weight decay
// 1e-5-0.1 and 2-16 epochs (log scales where a factor matters more than a step).
[[nodiscard]] SearchSpace default_search_space();

// "<file>: <field>: <problem>" for a bad space file (io::ConfigError).
// The file maps fields to {low, high[, log]} or {choices: [...]}; a listed field
// replaces the default's range, `only: [fields]` keeps just those dimensions.
[[nodiscard]] SearchSpace load_search_space(const std::filesystem::path& path);

// The value of every dimension's field in a configuration, as YAML text
// (what the field would be if the file left it to its default).
[[nodiscard]] std::vector<std::string> values_in(const SearchSpace& space, const training::TrainConfig& config);

}  // namespace gaitdds::offline::tuning
