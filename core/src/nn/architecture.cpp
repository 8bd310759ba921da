#include "gaitdds/core/nn/architecture.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace gaitdds::core::nn {

namespace {
constexpr std::array<std::pair<Activation, std::string_view>, 4> kActivationNames = {{
    {Activation::Linear, "linear"},
    {Activation::Relu, "relu"},
    {Activation::Tanh, "tanh"},
    {Activation::Softmax, "softmax"},
}};
}  // namespace

std::string_view to_string(Activation activation) {
  for (const auto& [value, name] : kActivationNames) {
    if (value == activation) {
      return name;
    }
  }
  return "unknown";
}

Activation parse_activation(std::string_view name) {
  for (const auto& [value, known] : kActivationNames) {
    if (known == name) {
      return value;
    }
  }
  throw std::invalid_argument("unknown activation '" + std::string(name) + "' (linear, relu, tanh, softmax)");
}

std::size_t Architecture::parameter_count() const {
  std::size_t count = 0;
  std::size_t fan_in = inputs;
  for (const auto& layer : layers) {
    count += layer.units * fan_in + layer.units;
    fan_in = layer.units;
  }
  return count;
}

void Architecture::validate() const {
  if (inputs == 0) {
    throw std::invalid_argument("architecture: inputs must be >= 1");
  }
  if (layers.empty()) {
    throw std::invalid_argument("architecture: at least one layer is needed");
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (layers[i].units == 0) {
      throw std::invalid_argument("architecture: layer " + std::to_string(i) + " has 0 units");
    }
    if (layers[i].activation == Activation::Softmax && i + 1 != layers.size()) {
      throw std::invalid_argument("architecture: softmax is only allowed on the output layer");
    }
  }
}

Architecture Architecture::estimator(std::size_t inputs) {
  return {inputs, {{128, Activation::Relu}, {128, Activation::Relu}, {128, Activation::Relu}, {3, Activation::Linear}}};
}

Architecture Architecture::classifier(std::size_t inputs) {
  return {inputs, {{128, Activation::Tanh}, {128, Activation::Tanh}, {3, Activation::Softmax}}};
}

}  // namespace gaitdds::core::nn
