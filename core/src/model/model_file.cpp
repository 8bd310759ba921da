#include "gaitdds/core/model/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/core/io/crc32.hpp"

static_assert(std::endian::native == std::endian::little, "model files store little-endian floats");

namespace gaitdds::core::model {

namespace {

constexpr const char* kMagic = "GAITDDS-MODEL";

std::vector<float> flatten_weights(const nn::Mlp<float>& network) {
  std::vector<float> flat;
  for (const auto& layer : network.layers()) {
    for (Eigen::Index r = 0; r < layer.weights.rows(); ++r) {
      for (Eigen::Index c = 0; c < layer.weights.cols(); ++c) {
        flat.push_back(layer.weights(r, c));
      }
    }
    flat.insert(flat.end(), layer.bias.data(), layer.bias.data() + layer.bias.size());
  }
  return flat;
}

void unflatten_weights(const std::vector<float>& flat, nn::Mlp<float>& network) {
  std::size_t i = 0;
  for (auto& layer : network.layers()) {
    for (Eigen::Index r = 0; r < layer.weights.rows(); ++r) {
      for (Eigen::Index c = 0; c < layer.weights.cols(); ++c) {
        layer.weights(r, c) = flat[i++];
      }
    }
    for (Eigen::Index r = 0; r < layer.bias.size(); ++r) {
      layer.bias(r) = flat[i++];
    }
  }
}

std::uint32_t weights_crc(const std::vector<float>& flat) {
  return io::crc32(std::as_bytes(std::span<const float>(flat)));
}

std::string hex32(std::uint32_t value) {
  std::ostringstream out;
  out << "0x" << std::hex << value;
  return out.str();
}

std::string header_yaml(const Model& model, const std::vector<float>& flat) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kModelFormatVersion;
  out << YAML::Key << "model_id" << YAML::Value << model.model_id;
  out << YAML::Key << "kind" << YAML::Value << to_string(model.kind);

  const nn::Architecture& architecture = model.network.architecture();
  out << YAML::Key << "architecture" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "inputs" << YAML::Value << architecture.inputs;
  out << YAML::Key << "layers" << YAML::Value << YAML::BeginSeq;
  for (const auto& layer : architecture.layers) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "units" << YAML::Value << layer.units << YAML::Key
        << "activation" << YAML::Value << std::string(nn::to_string(layer.activation)) << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;

  const signal::FeatureConfig& f = model.features;
  out << YAML::Key << "feature_config" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sample_rate_hz" << YAML::Value << f.sample_rate_hz;
  out << YAML::Key << "lowpass" << YAML::Value << "butterworth order 2, bilinear with pre-warping";
  out << YAML::Key << "lowpass_cutoff_hz" << YAML::Value << f.lowpass_cutoff_hz;
  out << YAML::Key << "angle_time_constant_s" << YAML::Value << f.angle_time_constant_s;
  out << YAML::Key << "velocity_time_constant_s" << YAML::Value << f.velocity_time_constant_s;
  out << YAML::Key << "window_length_samples" << YAML::Value << f.window_length_samples;
  out << YAML::Key << "input_channels" << YAML::Value << YAML::Flow
      << std::vector<std::string>{"acc_long_mps2", "acc_ap_mps2", "gyro_ml_radps"};
  out << YAML::Key << "features" << YAML::Value << YAML::Flow
      << std::vector<std::string>(signal::kFeatureNames.begin(), signal::kFeatureNames.end());
  out << YAML::Key << "window_layout" << YAML::Value << "oldest sample first, 6 features per sample";
  out << YAML::Key << "normalization" << YAML::Value << "per device, z-score over its steady level walking";
  out << YAML::EndMap;

  out << YAML::Key << "outputs" << YAML::Value << YAML::Flow << model.output_names;
  out << YAML::Key << "output_scaling" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mean" << YAML::Value << YAML::Flow << model.scaling.mean;
  out << YAML::Key << "std" << YAML::Value << YAML::Flow << model.scaling.std;
  out << YAML::EndMap;

  const TrainingMetadata& t = model.training;
  out << YAML::Key << "training" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "data" << YAML::Value << t.data;
  out << YAML::Key << "seed" << YAML::Value << t.seed;
  out << YAML::Key << "epochs_run" << YAML::Value << t.epochs_run;
  out << YAML::Key << "best_epoch" << YAML::Value << t.best_epoch;
  out << YAML::Key << "train_loss" << YAML::Value << t.train_loss;
  out << YAML::Key << "validation_loss" << YAML::Value << t.validation_loss;
  out << YAML::Key << "created_utc" << YAML::Value << t.created_utc;
  out << YAML::Key << "loss" << YAML::Value << std::string(nn::to_string(t.options.loss));
  out << YAML::Key << "batch_size" << YAML::Value << t.options.batch_size;
  out << YAML::Key << "patience" << YAML::Value << t.options.patience;
  out << YAML::Key << "dropout_rate" << YAML::Value << t.options.dropout_rate;
  out << YAML::Key << "learning_rate" << YAML::Value << t.options.adam.learning_rate;
  if (t.options.adam.weight_decay > 0.0) {  // absent: plain Adam (files from before it existed too)
    out << YAML::Key << "weight_decay" << YAML::Value << t.options.adam.weight_decay;
  }
  out << YAML::EndMap;

  out << YAML::Key << "weights" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "encoding" << YAML::Value << "float32 little-endian; per layer weights row-major, then biases";
  out << YAML::Key << "count" << YAML::Value << flat.size();
  out << YAML::Key << "crc32" << YAML::Value << hex32(weights_crc(flat));
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// Reads header fields, turning every failure into "<path>: <field>: <problem>".
class HeaderReader {
 public:
  HeaderReader(const YAML::Node& root, std::string path) : root_(root), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw ModelFileError(path_ + ": " + field + ": " + problem);
  }

  YAML::Node node(const std::string& dotted) const { return lookup(root_, dotted, dotted); }
  [[nodiscard]] bool has(const std::string& section, const std::string& key) const {
    return root_[section].IsMap() && root_[section][key];
  }

  template <typename T>
  T get(const std::string& dotted) const {
    const YAML::Node n = node(dotted);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(dotted, "has the wrong type (value '" + YAML::Dump(n) + "')");
    }
  }

 private:
  // Recursive on purpose: assigning one YAML::Node to another rebinds the tree.
  YAML::Node lookup(const YAML::Node& parent, std::string_view rest, const std::string& dotted) const {
    const auto dot = rest.find('.');
    const std::string key(rest.substr(0, dot));
    if (!parent.IsMap() || !parent[key]) {
      fail(dotted, "missing");
    }
    const YAML::Node child = parent[key];
    return dot == std::string_view::npos ? child : lookup(child, rest.substr(dot + 1), dotted);
  }

  YAML::Node root_;
  std::string path_;
};

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ModelFileError(path.string() + ": cannot open model file");
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) {
    throw ModelFileError(path.string() + ": cannot read model file");
  }
  return bytes;
}

}  // namespace

void save_model(const Model& model, const std::filesystem::path& path) {
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw ModelFileError(path.string() + ": refusing to write an inconsistent model: " + e.what());
  }
  const std::vector<float> flat = flatten_weights(model.network);
  const std::string header = header_yaml(model, flat);
  try {
    io::write_file_atomically(path, [&](std::ostream& out) {
      out << kMagic << "\n"
          << "header_bytes: " << header.size() << "\n"
          << header;
      out.write(reinterpret_cast<const char*>(flat.data()), static_cast<std::streamsize>(flat.size() * sizeof(float)));
    });
  } catch (const io::FileWriteError& e) {
    throw ModelFileError(e.what());
  }
}

namespace {

// A model file's three parts: the magic line and header size, the YAML
// header, the raw weights.
struct FileParts {
  std::string header_yaml;
  std::string_view weights;
};

FileParts split_model_file(const std::string& bytes, const std::string& p) {
  const std::string magic_line = std::string(kMagic) + "\n";
  if (bytes.compare(0, magic_line.size(), magic_line) != 0) {
    throw ModelFileError(p + ": not a gaitdds model file (first line is not " + kMagic + ")");
  }
  const auto size_line_end = bytes.find('\n', magic_line.size());
  const std::string size_prefix = "header_bytes: ";
  if (size_line_end == std::string::npos || bytes.compare(magic_line.size(), size_prefix.size(), size_prefix) != 0) {
    throw ModelFileError(p + ": header_bytes: missing on line 2");
  }
  std::size_t header_bytes = 0;
  try {
    header_bytes = std::stoul(bytes.substr(magic_line.size() + size_prefix.size()));
  } catch (const std::exception&) {
    throw ModelFileError(p + ": header_bytes: not a number");
  }
  const std::size_t header_start = size_line_end + 1;
  if (header_bytes > bytes.size() - header_start) {
    throw ModelFileError(p + ": truncated: header_bytes says " + std::to_string(header_bytes) + " but only " +
                         std::to_string(bytes.size() - header_start) + " bytes follow");
  }
  return {bytes.substr(header_start, header_bytes), std::string_view(bytes).substr(header_start + header_bytes)};
}

YAML::Node parse_header(const std::string& yaml, const std::string& p) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ModelFileError(p + ": header is not valid YAML (line " + std::to_string(e.mark.line + 3) + "): " + e.msg);
  }
}

nn::Architecture read_architecture(const HeaderReader& header, const std::string& p) {
  nn::Architecture architecture;
  architecture.inputs = header.get<std::size_t>("architecture.inputs");
  const YAML::Node layers = header.node("architecture.layers");
  if (!layers.IsSequence()) {
    header.fail("architecture.layers", "is not a list");
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const HeaderReader layer(layers[i], p);
    const std::string field = "architecture.layers[" + std::to_string(i) + "]";
    try {
      architecture.layers.push_back(
          {layer.get<std::size_t>("units"), nn::parse_activation(layer.get<std::string>("activation"))});
    } catch (const std::invalid_argument& e) {
      header.fail(field, e.what());
    } catch (const ModelFileError& e) {
      header.fail(field, std::string(e.what()).substr(p.size() + 2));
    }
  }
  try {
    architecture.validate();
  } catch (const std::invalid_argument& e) {
    header.fail("architecture", e.what());
  }
  return architecture;
}

void read_description(const HeaderReader& header, Model& model) {
  try {
    model.kind = parse_model_kind(header.get<std::string>("kind"));
  } catch (const std::invalid_argument& e) {
    header.fail("kind", e.what());
  }
  model.model_id = header.get<std::string>("model_id");
  model.features.sample_rate_hz = header.get<double>("feature_config.sample_rate_hz");
  model.features.lowpass_cutoff_hz = header.get<double>("feature_config.lowpass_cutoff_hz");
  model.features.angle_time_constant_s = header.get<double>("feature_config.angle_time_constant_s");
  model.features.velocity_time_constant_s = header.get<double>("feature_config.velocity_time_constant_s");
  model.features.window_length_samples = header.get<std::size_t>("feature_config.window_length_samples");
  model.output_names = header.get<std::vector<std::string>>("outputs");
  model.scaling.mean = header.get<std::vector<double>>("output_scaling.mean");
  model.scaling.std = header.get<std::vector<double>>("output_scaling.std");
}

TrainingMetadata read_training(const HeaderReader& header) {
  TrainingMetadata t;
  t.data = header.get<std::vector<std::string>>("training.data");
  t.seed = header.get<std::uint64_t>("training.seed");
  t.epochs_run = header.get<std::size_t>("training.epochs_run");
  t.best_epoch = header.get<std::size_t>("training.best_epoch");
  t.train_loss = header.get<double>("training.train_loss");
  t.validation_loss = header.get<double>("training.validation_loss");
  t.created_utc = header.get<std::string>("training.created_utc");
  t.options.loss = nn::parse_loss(header.get<std::string>("training.loss"));
  t.options.batch_size = header.get<std::size_t>("training.batch_size");
  t.options.patience = header.get<std::size_t>("training.patience");
  t.options.dropout_rate = header.get<double>("training.dropout_rate");
  t.options.adam.learning_rate = header.get<double>("training.learning_rate");
  if (header.has("training", "weight_decay")) {
    t.options.adam.weight_decay = header.get<double>("training.weight_decay");
  }
  return t;
}

// The weights after the header: their count, size and CRC must be the header's.
std::vector<float> read_weights(const HeaderReader& header, std::string_view weights, std::size_t expected_count,
                                const std::string& p) {
  const std::size_t count = header.get<std::size_t>("weights.count");
  if (count != expected_count) {
    header.fail("weights.count", "wrong shape: " + std::to_string(count) + " weights, the architecture needs " +
                                     std::to_string(expected_count));
  }
  if (weights.size() != count * sizeof(float)) {
    throw ModelFileError(p + ": " + (weights.size() < count * sizeof(float) ? "truncated" : "trailing bytes") +
                         ": weights take " + std::to_string(weights.size()) + " bytes, expected " +
                         std::to_string(count * sizeof(float)));
  }
  std::vector<float> flat(count);
  std::memcpy(flat.data(), weights.data(), weights.size());
  const std::string stored_crc = header.get<std::string>("weights.crc32");
  if (stored_crc != hex32(weights_crc(flat))) {
    header.fail("weights.crc32", "checksum mismatch: stored " + stored_crc + ", computed " + hex32(weights_crc(flat)) +
                                     " (file corrupted?)");
  }
  return flat;
}

}  // namespace

Model load_model(const std::filesystem::path& path) {
  const std::string p = path.string();
  const std::string bytes = read_whole_file(path);
  const FileParts parts = split_model_file(bytes, p);
  const YAML::Node root = parse_header(parts.header_yaml, p);
  const HeaderReader header(root, p);

  const int version = header.get<int>("format_version");
  if (version != kModelFormatVersion) {
    header.fail("format_version", "unknown version " + std::to_string(version) + " (this gaitdds reads " +
                                      std::to_string(kModelFormatVersion) + ")");
  }
  const nn::Architecture architecture = read_architecture(header, p);
  Model model;
  model.network = nn::Mlp<float>(architecture);
  read_description(header, model);
  model.training = read_training(header);
  unflatten_weights(read_weights(header, parts.weights, architecture.parameter_count(), p), model.network);
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw ModelFileError(p + ": " + e.what());
  }
  return model;
}

}  // namespace gaitdds::core::model
