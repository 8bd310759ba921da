#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/offline/eval/cross_validation.hpp"
#include "gaitdds/offline/tuning/objective.hpp"
#include "gaitdds/offline/tuning/search_space.hpp"
#include "gaitdds/offline/tuning/tuning_state.hpp"
#include "trial_config.hpp"

namespace gaitdds::tools::tune {

struct SearchSettings {
  std::filesystem::path out_dir;
  offline::tuning::SearchSpace space;
  offline::tuning::Objective objective = offline::tuning::Objective::BalancedAccuracy;
  std::size_t trials = 20;           // including the reference (the base configuration)
  std::size_t trials_per_round = 2;  // proposed together, from the same history
  std::size_t first_rung_folds = 3;  // folds every trial is scored on
  std::size_t reduction = 3;         // each rung keeps the best 1/reduction, on reduction times the folds
  std::size_t startup_trials = 5;    // drawn at random before the Parzen model proposes
  std::size_t margin_samples = 258;
  std::size_t max_weights = 0;  // networks with more weights and biases are not tried (0: any size)
  // Estimator searches: the pooled phase MAE a trial may lose against the
  // base configuration's on the same folds (points); past it, it ranks last.
  std::optional<double> max_phase_mae_rise_points;
  std::uint64_t seed = 1;
  unsigned jobs = 1;  // folds trained at the same time
};

// A resumable search (docs/training.md#gait-tune): trials proposed by the
// Parzen sampler, successive halving over the leave-one-subject-out folds
// (every trial scored on the first rung's folds, the best 1/reduction of
// those on reduction times as many, up to all), folds run `jobs` at a time,
// the state saved after every fold so an interrupted search goes on from it.
class HyperparameterSearch {
 public:
  // Throws UsageError-like std::invalid_argument for a state of another search.
  HyperparameterSearch(SearchSettings settings, const TrialConfigs& configs,
                       std::vector<offline::eval::SubjectRecordings> subjects, const std::atomic<bool>& stop_requested);

  // Until settings.trials trials exist and every rung they earned is scored;
  // false when interrupted (what finished is in the state).
  [[nodiscard]] bool run();
  void print_report() const;
  // best-<role>.yaml (gait-train, all the recordings) and
  // best-<role>.crossval.yaml; false when no trial has been scored on every fold.
  [[nodiscard]] bool write_best() const;

  [[nodiscard]] std::filesystem::path state_path() const { return settings_.out_dir / "tune-state.yaml"; }

 private:
  struct FoldTask {
    std::size_t trial;
    std::size_t subject;  // index into subjects_
  };

  void load_or_start_state();
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> description() const;
  void check_extremes() const;
  [[nodiscard]] std::size_t round_size() const { return std::max<std::size_t>(settings_.trials_per_round, 1); }
  void add_round();
  void add_trial(bool reference);
  void prepare_trial_config(std::size_t trial);
  [[nodiscard]] std::size_t weights_of(const std::vector<std::string>& values) const;
  bool complete_rungs();
  bool run_tasks(const std::vector<FoldTask>& tasks);
  void run_task(const FoldTask& task);
  [[nodiscard]] std::vector<std::size_t> trials_deserving(std::size_t rung) const;
  [[nodiscard]] std::optional<double> loss_at(const offline::tuning::TrialRecord& trial, std::size_t folds) const;
  [[nodiscard]] std::optional<double> value_at(const offline::tuning::TrialRecord& trial, std::size_t folds) const;
  [[nodiscard]] std::optional<offline::tuning::FoldTotals> pooled_at(const offline::tuning::TrialRecord& trial,
                                                                     std::size_t folds) const;
  [[nodiscard]] const offline::tuning::TrialRecord& base_trial() const;
  [[nodiscard]] std::string phase_bound_note(const offline::tuning::TrialRecord& trial, std::size_t folds) const;
  [[nodiscard]] std::optional<std::size_t> best_trial() const;
  [[nodiscard]] std::filesystem::path trial_dir(std::size_t trial) const;
  void save_state();

  SearchSettings settings_;
  const TrialConfigs& configs_;
  std::vector<offline::eval::SubjectRecordings> subjects_;
  std::vector<std::size_t> fold_order_;  // subject indexes; a rung scores the first rung_folds_[r]
  std::vector<std::size_t> rung_folds_;
  const std::atomic<bool>& stop_requested_;
  offline::tuning::TuningState state_;
  std::vector<offline::training::TrainConfig> trial_configs_;
  std::mutex state_mutex_;
};

}  // namespace gaitdds::tools::tune
