#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gaitdds/offline/tuning/objective.hpp"

namespace gaitdds::offline::tuning {

// One configuration of a search and the folds scored with it so far.
struct TrialRecord {
  std::size_t id = 0;
  bool reference = false;                   // the base configuration unchanged
  std::vector<std::string> values;          // per dimension of the space, as YAML text
  std::map<std::string, FoldTotals> folds;  // by left-out subject
  double training_seconds = 0.0;            // summed over its folds
};

// What a search is (role, objective, seed, space, base configuration,
// recordings: "key: value" lines) and what it has done. A search resumes only
// from a state of the same description.
struct TuningState {
  std::vector<std::pair<std::string, std::string>> description;
  std::vector<TrialRecord> trials;
};

// Throws io::ConfigError "<file>: <field>: <problem>".
[[nodiscard]] TuningState load_tuning_state(const std::filesystem::path& path);
// Written atomically: an interruption leaves the last complete state.
void save_tuning_state(const TuningState& state, const std::filesystem::path& path);

}  // namespace gaitdds::offline::tuning
