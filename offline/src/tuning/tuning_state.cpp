#include "gaitdds/offline/tuning/tuning_state.hpp"

#include <yaml-cpp/yaml.h>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/core/io/yaml_config.hpp"

namespace gaitdds::offline::tuning {

namespace {

void emit_totals(YAML::Emitter& out, const FoldTotals& t) {
  out << YAML::BeginMap;
  out << YAML::Key << "confusion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& row : t.confusion) {
    out << YAML::Flow << std::vector<std::size_t>(row.begin(), row.end());
  }
  out << YAML::EndSeq;
  out << YAML::Key << "phase_samples" << YAML::Value << t.phase_samples;
  out << YAML::Key << "phase_abs_error_sum_percent" << YAML::Value << t.phase_abs_error_sum_percent;
  out << YAML::Key << "slope_sign_samples" << YAML::Value << t.slope_sign_samples;
  out << YAML::Key << "slope_sign_correct" << YAML::Value << t.slope_sign_correct;
  out << YAML::EndMap;
}

class StateReader {
 public:
  explicit StateReader(std::filesystem::path path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw io::ConfigError(path_.string() + ": " + field + ": " + problem);
  }
  template <typename T>
  T get(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    if (!parent.IsMap() || !parent[key]) {
      fail(where + key, "missing");
    }
    try {
      return parent[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(where + key, "has the wrong type");
    }
  }

  FoldTotals totals(const YAML::Node& node, const std::string& where) const {
    FoldTotals t;
    const auto rows = get<std::vector<std::vector<std::size_t>>>(node, "confusion", where);
    if (rows.size() != 3) {
      fail(where + "confusion", "needs 3 rows");
    }
    for (std::size_t r = 0; r < 3; ++r) {
      if (rows[r].size() != 3) {
        fail(where + "confusion", "needs 3 columns per row");
      }
      std::copy(rows[r].begin(), rows[r].end(), t.confusion[r].begin());
    }
    t.phase_samples = get<std::size_t>(node, "phase_samples", where);
    t.phase_abs_error_sum_percent = get<double>(node, "phase_abs_error_sum_percent", where);
    t.slope_sign_samples = get<std::size_t>(node, "slope_sign_samples", where);
    t.slope_sign_correct = get<std::size_t>(node, "slope_sign_correct", where);
    return t;
  }

  TrialRecord trial(const YAML::Node& node, const std::string& where) const {
    TrialRecord t;
    t.id = get<std::size_t>(node, "id", where);
    t.reference = get<bool>(node, "reference", where);
    t.values = get<std::vector<std::string>>(node, "values", where);
    t.training_seconds = get<double>(node, "training_seconds", where);
    const YAML::Node folds = node["folds"];
    if (!folds.IsMap()) {
      fail(where + "folds", "missing or not a mapping");
    }
    for (const auto& fold : folds) {
      const auto subject = fold.first.as<std::string>();
      t.folds[subject] = totals(fold.second, where + "folds." + subject + ".");
    }
    return t;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace

TuningState load_tuning_state(const std::filesystem::path& path) {
  const StateReader reader(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    reader.fail("file", "cannot be read");
  } catch (const YAML::Exception& e) {
    reader.fail("file", std::string("is not YAML: ") + e.what());
  }
  TuningState state;
  const YAML::Node description = root["description"];
  if (!description.IsSequence()) {
    reader.fail("description", "missing or not a list");
  }
  for (std::size_t i = 0; i < description.size(); ++i) {
    const std::string where = "description[" + std::to_string(i) + "].";
    state.description.emplace_back(reader.get<std::string>(description[i], "key", where),
                                   reader.get<std::string>(description[i], "value", where));
  }
  const YAML::Node trials = root["trials"];
  if (!trials.IsSequence()) {
    reader.fail("trials", "missing or not a list");
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    state.trials.push_back(reader.trial(trials[i], "trials[" + std::to_string(i) + "]."));
  }
  return state;
}

void save_tuning_state(const TuningState& state, const std::filesystem::path& path) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "description" << YAML::Value << YAML::BeginSeq;
  for (const auto& [key, value] : state.description) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "key" << YAML::Value << key << YAML::Key << "value"
        << YAML::Value << value << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "trials" << YAML::Value << YAML::BeginSeq;
  for (const TrialRecord& t : state.trials) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << t.id;
    out << YAML::Key << "reference" << YAML::Value << t.reference;
    out << YAML::Key << "values" << YAML::Value << YAML::Flow << t.values;
    out << YAML::Key << "training_seconds" << YAML::Value << t.training_seconds;
    out << YAML::Key << "folds" << YAML::Value << YAML::BeginMap;
    for (const auto& [subject, totals] : t.folds) {
      out << YAML::Key << subject << YAML::Value;
      emit_totals(out, totals);
    }
    out << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  io::write_file_atomically(path, [&out](std::ostream& file) { file << out.c_str() << '\n'; });
}

}  // namespace gaitdds::offline::tuning
