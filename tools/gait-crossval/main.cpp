// gait-crossval: leave-one-subject-out cross-validation of the estimator, the
// classifier and the no-history baseline over labelled recordings
// (docs/training.md#cross-validation): each subject in turn is left out,
// the networks are trained on the others with early stopping on one of them,
// and the left-out subject is scored. Folds run in parallel.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "crossval_report.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/util/memory.hpp"
#include "gaitdds/offline/eval/cross_validation.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/eval/mode_slope_fusion.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "gaitdds/tools/fold_runner.hpp"

namespace {

using namespace gaitdds;
using namespace gaitdds::tools::crossval;

std::atomic<bool> g_stop_requested{false};

void request_stop(int /*signal*/) { g_stop_requested.store(true); }

struct Request {
  std::vector<std::string> recordings;
  std::array<std::string, kRoles> config_paths;
  std::string out_dir, json_path, test_rotation;
  std::vector<std::string> ensemble_dirs;
  std::optional<double> test_source_rate_hz;
  std::optional<double> test_time_stretch;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  FoldSettings settings;
};

// The folds, `jobs` at a time; results in subject order.
std::vector<FoldResult> run_folds(const Request& request,
                                  const std::vector<offline::eval::SubjectRecordings>& subjects) {
  std::vector<std::optional<FoldResult>> results(subjects.size());
  std::vector<std::string> errors(subjects.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  const Progress progress = [&](const std::string& line) {
    const std::lock_guard lock(print_mutex);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  const auto worker = [&] {
    for (std::size_t i = next++; i < subjects.size() && !g_stop_requested; i = next++) {
      try {
        results[i] = run_fold(request.settings, subjects, i, g_stop_requested, progress);
      } catch (const std::exception& e) {
        errors[i] = e.what();
        g_stop_requested = true;  // one fold that cannot run makes the table meaningless
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < std::min<std::size_t>(request.jobs, subjects.size()); ++j) {
    threads.emplace_back(worker);
  }
  for (std::thread& t : threads) {
    t.join();
  }
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    if (!errors[i].empty()) {
      throw std::runtime_error("fold " + subjects[i].subject + ": " + errors[i]);
    }
  }
  std::vector<FoldResult> folds;
  for (auto& r : results) {
    if (!r || r->interrupted) {
      return {};
    }
    folds.push_back(std::move(*r));
  }
  return folds;
}

// A request that cannot run: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void load_configs(Request& request) {
  bool any = false;
  for (std::size_t r = 0; r < kRoles; ++r) {
    if (request.config_paths[r].empty()) {
      continue;
    }
    try {
      request.settings.configs[r] =
          offline::training::load_train_config(request.config_paths[r], offline::training::DataChoice::PerFold);
    } catch (const offline::training::TrainConfigError& e) {
      throw UsageError(e.what());
    }
    const bool baseline = request.settings.configs[r]->role == offline::training::NetworkRole::Baseline;
    const bool estimator = request.settings.configs[r]->role == offline::training::NetworkRole::Estimator;
    const bool fits = r == kEstimator ? estimator : r == kClassifier ? !estimator && !baseline : baseline;
    if (!fits) {
      throw UsageError(request.config_paths[r] + ": model: --" + kRoleNames[r] +
                       "-config needs model: " + kRoleNames[r]);
    }
    if (request.settings.validation_subjects == 0 && request.settings.configs[r]->options.patience != 0) {
      throw UsageError(request.config_paths[r] +
                       ": patience: --validation-subjects 0 leaves no validation set to stop early on; set "
                       "patience: 0 and max_epochs");
    }
    any = true;
  }
  if (!any) {
    throw UsageError("give at least one of --estimator-config, --classifier-config, --baseline-config");
  }
  if (request.settings.fuse_mode_with_slope &&
      (!request.settings.configs[kEstimator] || !request.settings.configs[kClassifier])) {
    throw UsageError("--mode-with-slope needs both --estimator-config and --classifier-config");
  }
}

// Each fold's modes decided with the slope, the slope's likelihood from the
// other folds' answers.
void score_modes_with_slope(std::vector<FoldResult>& folds, const Request& request) {
  std::vector<std::vector<offline::eval::ModeSlopeAnswer>> answers;
  for (FoldResult& f : folds) {
    answers.push_back(std::move(f.mode_slope_answers));
  }
  const double sample_period_ms = 1000.0 / request.settings.configs[kClassifier]->features.sample_rate_hz;
  std::vector<offline::eval::ModelScores> scores =
      offline::eval::score_fused_modes_by_subject(answers, sample_period_ms);
  for (std::size_t i = 0; i < folds.size(); ++i) {
    folds[i].fused_mode_scores = std::move(scores[i]);
  }
}

// Every fold model an ensemble needs, with the features this run trains
// with, before any fold trains.
void check_ensemble_members(const Request& request, const std::vector<offline::eval::SubjectRecordings>& subjects) {
  for (const std::filesystem::path dir : request.ensemble_dirs) {
    for (const auto& subject : subjects) {
      for (std::size_t r = 0; r < kRoles; ++r) {
        if (!request.settings.configs[r]) {
          continue;
        }
        const std::filesystem::path path = fold_model_path(dir, subject.subject, static_cast<Role>(r));
        if (!std::filesystem::exists(path)) {
          throw UsageError(path.string() +
                           ": no such model (--ensemble-with needs the fold models of every configured network)");
        }
        if (core::model::load_model(path).features != request.settings.configs[r]->features) {
          throw UsageError(path.string() + ": features (window, sample rate, filters) differ from " +
                           request.config_paths[r] + "'s: an ensemble averages models of the same inputs");
        }
      }
    }
  }
}

int run(Request& request) {
  load_configs(request);
  if (!request.test_rotation.empty() &&
      !offline::eval::parse_rotation(request.test_rotation, request.settings.test_conditions)) {
    throw UsageError("--test-rotation: '" + request.test_rotation +
                     "' is not AXIS:DEGREES with AXIS anterior, proximal or right and |DEGREES| <= 180");
  }
  request.settings.test_conditions.source_rate_hz = request.test_source_rate_hz;
  request.settings.test_conditions.duration_factor = request.test_time_stretch;
  request.settings.out_dir = request.out_dir;
  std::vector<std::filesystem::path> paths(request.recordings.begin(), request.recordings.end());
  const std::vector<offline::eval::SubjectRecordings> subjects = offline::eval::group_by_subject(paths);
  check_ensemble_members(request, subjects);
  request.settings.ensemble_dirs.assign(request.ensemble_dirs.begin(), request.ensemble_dirs.end());
  std::printf("gait-crossval: %zu subjects, %zu recordings, %u fold(s) at a time, %zu validation subject(s) per fold\n",
              subjects.size(), paths.size(), std::min<unsigned>(request.jobs, static_cast<unsigned>(subjects.size())),
              request.settings.validation_subjects);
  for (const auto& s : subjects) {
    std::printf("  subject %-8s %3zu recordings%s%s\n", s.subject.c_str(), s.paths.size(),
                s.has_phase_labels ? "" : ", no phase labels", s.has_mode_labels ? "" : ", no mode labels");
  }
  std::fflush(stdout);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::vector<FoldResult> folds = run_folds(request, subjects);
  if (folds.empty()) {
    std::fprintf(stderr,
                 "gait-crossval: interrupted; finished models stay in %s (--keep-existing-models goes on from them)\n",
                 request.out_dir.c_str());
    return 130;
  }
  if (request.settings.fuse_mode_with_slope) {
    score_modes_with_slope(folds, request);
  }
  print_report(folds, request.settings);
  const std::string json = request.json_path.empty() ? request.out_dir + "/crossval.json" : request.json_path;
  write_json(folds, request.settings, json);
  std::printf("\nwrote %s and the fold models in %s\n", json.c_str(), request.out_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-crossval: leave-one-subject-out cross-validation. For each subject (metadata 'subject') of the\n"
      "recordings: train each configured network on the other subjects, with early stopping on the next\n"
      "subject(s) in order that carry its labels, score the left-out subject; print the folds, pooled and\n"
      "mean ± sd in the layout of Table II, with balanced accuracy, recall per mode and transitions apart."};
  Request request;
  app.add_option("recordings", request.recordings, "labelled recordings of at least three subjects")->required();
  app.add_option("--estimator-config", request.config_paths[kEstimator],
                 "gait-train YAML of the estimator without train, validation, output, log");
  app.add_option("--classifier-config", request.config_paths[kClassifier], "... of the classifier");
  app.add_option("--baseline-config", request.config_paths[kBaseline], "... of the no-history baseline");
  app.add_option("--out", request.out_dir, "folder for the fold models and logs (fold-<subject>/)")->required();
  app.add_option("--json", request.json_path, "scores as JSON (default: OUT/crossval.json)");
  app.add_option("--jobs", request.jobs, "folds trained at the same time (one thread each)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--validation-subjects", request.settings.validation_subjects,
                 "subjects per fold for early stopping, taken from the training side (0: none; the "
                 "configurations then need patience: 0, a fixed number of epochs)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app.add_option("--margin-samples", request.settings.margin_samples,
                 "samples before and after each labelled mode change scored apart, as transitions")
      ->capture_default_str();
  app.add_option("--max-epochs", request.settings.max_epochs, "override the configurations' max_epochs")
      ->check(CLI::Range(1, 100000));
  app.add_option("--test-rotation", request.test_rotation,
                 "score the left-out subject with the sensor turned, e.g. proximal:10 (AXIS:DEGREES, axes anterior, "
                 "proximal, right): a mounting the models never saw");
  app.add_option("--test-source-rate-hz", request.test_source_rate_hz,
                 "score the left-out subject as if its IMU had sampled at this rate (e.g. 40), resampled to the "
                 "pipeline's rate")
      ->check(CLI::Range(10.0, 1000.0));
  app.add_option("--test-time-stretch", request.test_time_stretch,
                 "score the left-out subject walking at another cadence: its recordings stretched in time by this "
                 "factor (e.g. 1.15: 15 % slower)")
      ->check(CLI::Range(0.5, 2.0));
  app.add_option("--mode-smoothing-ms", request.settings.mode_smoothing_ms,
                 "score the classifiers' mode probabilities averaged over this long, as the classifier service's "
                 "mode_smoothing_ms does (0: per sample)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--slope-smoothing-ms", request.settings.slope_smoothing_ms,
                 "score the estimator's slope averaged over this long, as the estimator service's "
                 "slope_smoothing_ms does (0: per sample)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--ensemble-with", request.ensemble_dirs,
                 "score each network as the mean of its fold model and the same fold's model in this earlier --out "
                 "folder (repeatable; e.g. runs with other seeds)")
      ->allow_extra_args(false);
  app.add_flag(
      "--mode-with-slope", request.settings.fuse_mode_with_slope,
      "also score the modes decided by the classifier and the estimator's slope together (Bayes' rule, the slope's "
      "spread in each mode measured on the other subjects)");
  app.add_flag("--keep-existing-models", request.settings.keep_existing_models,
               "a fold model that exists in OUT is scored, not trained again (to go on after an interruption)");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  gaitdds::core::util::keep_freed_memory_for_reuse();
  try {
    return run(request);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gait-crossval: %s\n", e.what());
    return 2;
  } catch (const offline::eval::CrossValidationError& e) {
    std::fprintf(stderr, "gait-crossval: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-crossval: %s\n", e.what());
    return 1;
  }
}
