#include "gaitdds/offline/tuning/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "gaitdds/core/io/yaml_config.hpp"

namespace gaitdds::offline::tuning {

namespace {

using Kind = Dimension::Kind;

std::string format_real(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

double parse_number(const std::string& field, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument(field + ": '" + text + "' is not a number");
  }
  return value;
}

Dimension numeric(const std::string& field, Kind kind, double low, double high, bool log_scale) {
  return Dimension{field, kind, low, high, log_scale, {}};
}

}  // namespace

std::string Dimension::value_at(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (kind == Kind::Choice) {
    const auto index = std::min(static_cast<std::size_t>(u * static_cast<double>(choices.size())), choices.size() - 1);
    return choices[index];
  }
  const double value =
      log_scale ? std::exp(std::log(low) + u * (std::log(high) - std::log(low))) : low + u * (high - low);
  if (kind == Kind::Integer) {
    return std::to_string(static_cast<long long>(std::llround(std::clamp(value, low, high))));
  }
  return format_real(value);
}

double Dimension::unit_of(const std::string& value) const {
  if (kind == Kind::Choice) {
    const auto it = std::find(choices.begin(), choices.end(), value);
    if (it == choices.end()) {
      throw std::invalid_argument(field + ": '" + value + "' is not one of the choices");
    }
    return (static_cast<double>(it - choices.begin()) + 0.5) / static_cast<double>(choices.size());
  }
  const double x = std::clamp(parse_number(field, value), low, high);
  return log_scale ? (std::log(x) - std::log(low)) / (std::log(high) - std::log(low)) : (x - low) / (high - low);
}

const std::vector<std::string>& tunable_fields() {
  static const std::vector<std::string> fields = {"window_length_samples", "hidden_layers", "hidden_units",
                                                  "hidden_activation",     "learning_rate", "batch_size",
                                                  "dropout_rate",          "weight_decay",  "max_epochs"};
  return fields;
}

SearchSpace default_search_space() {
  return {
      numeric("window_length_samples", Kind::Integer, 20, 120, false),
      numeric("hidden_layers", Kind::Integer, 1, 4, false),
      numeric("hidden_units", Kind::Integer, 32, 256, true),
      Dimension{"hidden_activation", Kind::Choice, 0, 1, false, {"relu", "tanh"}},
      numeric("learning_rate", Kind::Real, 1e-4, 1e-2, true),
      numeric("batch_size", Kind::Integer, 256, 8192, true),
      numeric("dropout_rate", Kind::Real, 0.0, 0.5, false),
      numeric("weight_decay", Kind::Real, 1e-5, 0.1, true),
      numeric("max_epochs", Kind::Integer, 2, 16, true),
  };
}

SearchSpace load_search_space(const std::filesystem::path& path) {
  const io::YamlConfigReader reader = io::YamlConfigReader::load_file(path);
  std::set<std::string> known(tunable_fields().begin(), tunable_fields().end());
  known.insert("only");
  reader.reject_unknown(known);
  SearchSpace space = default_search_space();
  for (Dimension& d : space) {
    if (!reader.has(d.field)) {
      continue;
    }
    const io::YamlConfigReader range = reader.section(d.field);
    if (d.kind == Kind::Choice) {
      range.reject_unknown({"choices"});
      d.choices = range.required<std::vector<std::string>>("choices");
      if (d.choices.empty()) {
        range.fail("choices", "needs at least one");
      }
      continue;
    }
    range.reject_unknown({"low", "high", "log"});
    d.low = range.required<double>("low");
    d.high = range.required<double>("high");
    range.optional("log", d.log_scale);
    if (!(d.low < d.high)) {
      range.fail("high", "must be above low");
    }
    if (d.log_scale && !(d.low > 0.0)) {
      range.fail("low", "must be > 0 on a log scale");
    }
  }
  if (reader.has("only")) {
    const auto only = reader.required<std::vector<std::string>>("only");
    for (const std::string& field : only) {
      if (known.count(field) == 0 || field == "only") {
        reader.fail("only", "'" + field + "' is not a tunable field");
      }
    }
    std::erase_if(space,
                  [&](const Dimension& d) { return std::find(only.begin(), only.end(), d.field) == only.end(); });
  }
  if (space.empty()) {
    reader.fail("only", "leaves nothing to tune");
  }
  return space;
}

std::vector<std::string> values_in(const SearchSpace& space, const training::TrainConfig& config) {
  const nn::Architecture architecture = config.architecture();
  std::vector<std::string> values;
  for (const Dimension& d : space) {
    const std::string& f = d.field;
    if (f == "window_length_samples") {
      values.push_back(std::to_string(config.features.window_length_samples));
    } else if (f == "hidden_layers") {
      values.push_back(std::to_string(architecture.layers.size() - 1));
    } else if (f == "hidden_units") {
      values.push_back(std::to_string(architecture.layers.front().units));
    } else if (f == "hidden_activation") {
      values.emplace_back(nn::to_string(architecture.layers.front().activation));
    } else if (f == "learning_rate") {
      values.push_back(format_real(config.options.adam.learning_rate));
    } else if (f == "batch_size") {
      values.push_back(std::to_string(config.options.batch_size));
    } else if (f == "dropout_rate") {
      values.push_back(format_real(config.options.dropout_rate));
    } else if (f == "weight_decay") {
      values.push_back(format_real(config.options.adam.weight_decay));
    } else if (f == "max_epochs") {
      values.push_back(std::to_string(config.options.max_epochs));
    } else {
      throw std::invalid_argument(f + ": not a tunable field");
    }
  }
  return values;
}

}  // namespace gaitdds::offline::tuning
