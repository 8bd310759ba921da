#include "gaitdds/core/io/yaml_config.hpp"

namespace gaitdds::core::io {

YamlConfigReader YamlConfigReader::load_file(const std::filesystem::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw ConfigError(path.string() + ": cannot open configuration file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path.string() + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(path.string() + ": must be a YAML mapping of field: value");
  }
  return YamlConfigReader(root, path, "");
}

void YamlConfigReader::fail(const std::string& field, const std::string& problem) const {
  std::string where = prefix_ + field;
  if (field.empty() && !where.empty()) {
    where.pop_back();  // the section itself: "link", not "link."
  }
  throw ConfigError(file_.string() + ": " + where + ": " + problem);
}

std::vector<std::filesystem::path> YamlConfigReader::path_list(const std::string& field) const {
  std::vector<std::filesystem::path> paths;
  for (const auto& p : required<std::vector<std::string>>(field)) {
    paths.push_back(resolve(p));
  }
  if (paths.empty()) {
    fail(field, "needs at least one entry");
  }
  return paths;
}

std::filesystem::path YamlConfigReader::resolve(const std::string& path) const {
  const std::filesystem::path candidate(path);
  return candidate.is_absolute() ? candidate : file_.parent_path() / candidate;
}

YamlConfigReader YamlConfigReader::section(const std::string& field) const {
  if (!node_[field]) {
    fail(field, "missing");
  }
  if (!node_[field].IsMap()) {
    fail(field, "must be a mapping of field: value");
  }
  return YamlConfigReader(node_[field], file_, prefix_ + field + ".");
}

std::optional<YamlConfigReader> YamlConfigReader::optional_section(const std::string& field) const {
  if (!node_[field]) {
    return std::nullopt;
  }
  return section(field);
}

std::vector<YamlConfigReader> YamlConfigReader::section_list(const std::string& field) const {
  const YAML::Node list = node_[field];
  if (!list) {
    fail(field, "missing");
  }
  if (!list.IsSequence() || list.size() == 0) {
    fail(field, "must be a non-empty list");
  }
  std::vector<YamlConfigReader> sections;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = prefix_ + field + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) {
      throw ConfigError(file_.string() + ": " + name + ": must be a mapping of field: value");
    }
    sections.push_back(YamlConfigReader(list[i], file_, name + "."));
  }
  return sections;
}

void YamlConfigReader::reject_unknown(const std::set<std::string>& known) const {
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const auto key = entry.first.as<std::string>();
    if (!known.contains(key)) {
      fail(key, "unknown field (typo?)");
    }
    // yaml-cpp keeps both and reads the first: which one was meant is unknowable.
    if (!seen.insert(key).second) {
      fail(key, "given twice");
    }
  }
}

}  // namespace gaitdds::core::io
