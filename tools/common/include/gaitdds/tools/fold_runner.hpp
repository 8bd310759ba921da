#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/offline/eval/cross_validation.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/eval/mode_slope_fusion.hpp"
#include "gaitdds/offline/eval/test_conditions.hpp"
#include "gaitdds/offline/training/train_config.hpp"

namespace gaitdds::tools::crossval {

enum Role : std::size_t { kEstimator, kClassifier, kBaseline, kRoles };
inline constexpr std::array<const char*, kRoles> kRoleNames = {"estimator", "classifier", "baseline"};

struct FoldSettings {
  std::array<std::optional<offline::training::TrainConfig>, kRoles> configs;  // a role without one is not trained
  std::filesystem::path out_dir;
  std::size_t validation_subjects = 1;
  std::size_t margin_samples = 258;
  std::size_t max_epochs = 0;  // 0: the configuration's
  bool keep_existing_models = false;
  double mode_smoothing_ms = 0.0;   // the classifiers' probabilities averaged over this long before scoring (0: not)
  double slope_smoothing_ms = 0.0;  // the estimator's slope averaged over this long before scoring (0: not)
  offline::eval::TestConditions test_conditions;  // applied to the left-out subject's recordings only
  // Each network scored as the mean of this run's fold model and the same
  // fold's model in each of these earlier --out folders (an ensemble).
  std::vector<std::filesystem::path> ensemble_dirs;
  // Also keep what the classifier and the estimator both answered on the
  // left-out subject, to decide its modes with the slope too (needs both).
  bool fuse_mode_with_slope = false;
};

// The model of a role for a fold, in a crossval --out folder.
[[nodiscard]] std::filesystem::path fold_model_path(const std::filesystem::path& out_dir, const std::string& subject,
                                                    Role role);

// What one fold gives: the left-out subject's scores per role.
struct FoldResult {
  std::string subject;
  std::array<offline::eval::ModelScores, kRoles> scores;
  std::array<std::vector<std::string>, kRoles> validation_subjects;
  std::array<std::size_t, kRoles> kept_epoch{};  // the epoch whose weights the model holds (0: role not trained)
  std::vector<offline::eval::ModeSlopeAnswer> mode_slope_answers;  // with fuse_mode_with_slope
  // The left-out subject's modes decided with the slope too, the slope's
  // likelihood taken from the other folds' answers (filled after every fold).
  std::optional<offline::eval::ModelScores> fused_mode_scores;
  bool interrupted = false;
};

using Progress = std::function<void(const std::string& line)>;

// Trains every configured network without the subject (threads: 1, so the
// models are the same bit for bit on every run), saves them in
// out_dir/fold-<subject>/, and scores the subject's recordings with them
// (with the ensemble_dirs' models of the fold, if any), normalised as each
// configuration trains. An interrupted training saves
// nothing. Throws what training, loading and scoring throw.
[[nodiscard]] FoldResult run_fold(const FoldSettings& settings,
                                  const std::vector<offline::eval::SubjectRecordings>& subjects, std::size_t test_index,
                                  const std::atomic<bool>& stop_requested, const Progress& progress);

}  // namespace gaitdds::tools::crossval
