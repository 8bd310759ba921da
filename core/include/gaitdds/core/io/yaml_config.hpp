#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitdds::core::io {

// A configuration file that cannot be used. The message is one line:
// "<file>: <field path>: <problem>".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads one YAML mapping of a configuration file, naming the file and the
// full field path ("link.serial.baud_rate", "devices[1].mounting") in every
// error. Relative paths in the file are relative to the file's folder.
class YamlConfigReader {
 public:
  // Throws ConfigError when the file is missing, not YAML, or not a mapping.
  [[nodiscard]] static YamlConfigReader load_file(const std::filesystem::path& path);

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

  [[nodiscard]] bool has(const std::string& field) const { return static_cast<bool>(node_[field]); }

  template <typename T>
  [[nodiscard]] T required(const std::string& field) const {
    if (!node_[field]) {
      fail(field, "missing");
    }
    return as<T>(field);
  }
  template <typename T>
  void optional(const std::string& field, T& value) const {
    if (node_[field]) {
      value = as<T>(field);
    }
  }
  [[nodiscard]] std::filesystem::path path_field(const std::string& field) const {
    return resolve(required<std::string>(field));
  }
  [[nodiscard]] std::vector<std::filesystem::path> path_list(const std::string& field) const;
  [[nodiscard]] std::filesystem::path resolve(const std::string& path) const;

  // A nested mapping; missing → fail("missing").
  [[nodiscard]] YamlConfigReader section(const std::string& field) const;
  [[nodiscard]] std::optional<YamlConfigReader> optional_section(const std::string& field) const;
  // A sequence of mappings, e.g. one per device; empty → fail.
  [[nodiscard]] std::vector<YamlConfigReader> section_list(const std::string& field) const;

  void reject_unknown(const std::set<std::string>& known) const;
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

 private:
  YamlConfigReader(YAML::Node node, std::filesystem::path file, std::string prefix)
      : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {}

  template <typename T>
  T as(const std::string& field) const {
    try {
      return node_[field].template as<T>();
    } catch (const YAML::Exception&) {
      fail(field, "has the wrong type (value '" + YAML::Dump(node_[field]) + "')");
    }
  }

  YAML::Node node_;
  std::filesystem::path file_;
  std::string prefix_;  // "" at the top, "link." inside link:
};

}  // namespace gaitdds::core::io
