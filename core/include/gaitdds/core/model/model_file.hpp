#pragma once

#include <filesystem>
#include <stdexcept>

#include "gaitdds/core/model/model.hpp"

namespace gaitdds::core::model {

// The model file format, version 1 (docs/model-file.md):
//   line 1   "GAITDDS-MODEL"
//   line 2   "header_bytes: N"
//   N bytes  YAML header: format version, kind, architecture, feature
//            configuration, output names and scaling, training metadata,
//            weight count and CRC-32
//   rest     the weights, float32 little-endian, layer by layer: weights
//            row-major (units × fan_in), then biases
inline constexpr int kModelFormatVersion = 1;

// One line: "<path>: <what is wrong>".
class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes to a temporary file beside `path` and renames it, so a crash never
// leaves a half-written model under the real name. Throws ModelFileError.
void save_model(const Model& model, const std::filesystem::path& path);

// Validates everything (magic, version, header fields, shapes, size, CRC,
// finite weights) and throws ModelFileError naming the file and the problem.
[[nodiscard]] Model load_model(const std::filesystem::path& path);

}  // namespace gaitdds::core::model
