// gait-tune: a hyper-parameter search whose objective is the
// leave-one-subject-out cross-validated score (docs/training.md#gait-tune):
// trials proposed by a tree-structured Parzen estimator, successive halving
// over the folds, folds in parallel, seeded and resumable.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "gaitdds/core/util/memory.hpp"
#include "gaitdds/offline/eval/cross_validation.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "search.hpp"
#include "trial_config.hpp"

namespace {

using namespace gaitdds;
using namespace gaitdds::tools::tune;

std::atomic<bool> g_stop_requested{false};

void request_stop(int /*signal*/) { g_stop_requested.store(true); }

// A request that cannot run: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Request {
  std::vector<std::string> recordings;
  std::string config_path, space_path, objective;
  SearchSettings settings;
};

offline::tuning::Objective choose_objective(const Request& request, const TrialConfigs& configs) {
  if (request.objective.empty()) {
    return configs.base().role == offline::training::NetworkRole::Estimator
               ? offline::tuning::Objective::PhaseMae
               : offline::tuning::Objective::BalancedAccuracy;
  }
  const auto objective = offline::tuning::parse_objective(request.objective);
  if (!objective) {
    throw UsageError("--objective: '" + request.objective +
                     "' is not balanced-accuracy, accuracy, phase-mae or slope-sign");
  }
  const bool estimator = configs.base().role == offline::training::NetworkRole::Estimator;
  const bool estimator_objective =
      *objective == offline::tuning::Objective::PhaseMae || *objective == offline::tuning::Objective::SlopeSign;
  if (estimator != estimator_objective) {
    throw UsageError("--objective " + request.objective + " does not score a " + configs.role_name());
  }
  return *objective;
}

// The subjects whose recordings carry the labels the role learns from.
std::vector<offline::eval::SubjectRecordings> labelled_subjects(const Request& request, const TrialConfigs& configs) {
  std::vector<std::filesystem::path> paths(request.recordings.begin(), request.recordings.end());
  std::vector<offline::eval::SubjectRecordings> subjects;
  const bool estimator = configs.base().role == offline::training::NetworkRole::Estimator;
  for (auto& s : offline::eval::group_by_subject(paths)) {
    if (estimator ? s.has_phase_labels : s.has_mode_labels) {
      subjects.push_back(std::move(s));
    }
  }
  if (subjects.size() < 3) {
    throw UsageError("the recordings hold " + std::to_string(subjects.size()) + " subject(s) with " +
                     (estimator ? "phase" : "mode") + " labels; a cross-validated search needs at least 3");
  }
  return subjects;
}

int run(Request& request) {
  std::optional<TrialConfigs> configs;
  try {
    configs.emplace(request.config_path);
    request.settings.space = request.space_path.empty() ? offline::tuning::default_search_space()
                                                        : offline::tuning::load_search_space(request.space_path);
  } catch (const offline::training::TrainConfigError& e) {
    throw UsageError(e.what());
  }
  if (configs->base().role == offline::training::NetworkRole::Baseline) {
    std::erase_if(request.settings.space, [](const auto& d) { return d.field == "window_length_samples"; });
  }
  request.settings.objective = choose_objective(request, *configs);
  if (request.settings.max_phase_mae_rise_points &&
      request.settings.objective != offline::tuning::Objective::SlopeSign) {
    throw UsageError(
        "--max-phase-mae-rise bounds what a search by the slope's sign (--objective slope-sign) may "
        "spend of the phase MAE; this search's objective is " +
        std::string(offline::tuning::to_string(request.settings.objective)));
  }
  std::vector<offline::eval::SubjectRecordings> subjects = labelled_subjects(request, *configs);
  std::printf("gait-tune: %s, %zu subjects, up to %zu trials, %u fold(s) at a time, searching",
              configs->role_name().c_str(), subjects.size(), request.settings.trials, request.settings.jobs);
  for (const auto& d : request.settings.space) {
    std::printf(" %s", d.field.c_str());
  }
  std::printf("\n");
  std::fflush(stdout);
  std::unique_ptr<HyperparameterSearch> search;
  try {
    search = std::make_unique<HyperparameterSearch>(request.settings, *configs, std::move(subjects), g_stop_requested);
  } catch (const offline::training::TrainConfigError& e) {
    throw UsageError(std::string(e.what()) + " (a value at an end of the search space)");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const bool finished = search->run();
  search->print_report();
  if (!finished) {
    std::fprintf(stderr, "gait-tune: interrupted; %s holds every finished fold: the same command goes on from it\n",
                 search->state_path().c_str());
    return 130;
  }
  (void)search->write_best();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-tune: search the hyper-parameters of one network for the best leave-one-subject-out score. Each\n"
      "trial is a gait-train configuration (the base with the searched fields set) trained on all other\n"
      "subjects of a fold for its fixed number of epochs; trials are proposed by a tree-structured Parzen\n"
      "estimator and scored by successive halving over the folds. Resumes from OUT/tune-state.yaml."};
  Request request;
  app.add_option("recordings", request.recordings, "labelled recordings of at least three subjects")->required();
  app.add_option("--config", request.config_path,
                 "base gait-train YAML, the per-fold form of gait-crossval (no train, validation, output, log), "
                 "patience: 0")
      ->required();
  app.add_option("--out", request.settings.out_dir, "folder for the state, the trials' models and the best YAML")
      ->required();
  app.add_option("--space", request.space_path,
                 "YAML of the searched fields' ranges (default: the built-in space, docs/training.md#gait-tune)");
  app.add_option("--objective", request.objective,
                 "balanced-accuracy or accuracy (classifiers, default balanced-accuracy), phase-mae or slope-sign "
                 "(estimator, default phase-mae)");
  app.add_option("--trials", request.settings.trials, "trials in all, the base configuration the first")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  request.settings.jobs = std::max(1U, std::thread::hardware_concurrency());
  app.add_option("--jobs", request.settings.jobs, "folds trained at the same time (one thread each)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  request.settings.trials_per_round = request.settings.jobs;
  app.add_option("--trials-per-round", request.settings.trials_per_round,
                 "trials proposed together from the same history (default: --jobs)")
      ->check(CLI::Range(1, 256));
  app.add_option("--first-rung-folds", request.settings.first_rung_folds,
                 "folds every trial is scored on before the best 1/reduction go on")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--reduction", request.settings.reduction,
                 "each rung keeps the best 1/REDUCTION of the trials, on REDUCTION times the folds")
      ->check(CLI::Range(2, 16))
      ->capture_default_str();
  app.add_option("--startup-trials", request.settings.startup_trials,
                 "trials drawn uniformly at random before the Parzen estimator proposes")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--margin-samples", request.settings.margin_samples,
                 "samples before and after each labelled mode change left out of the steady scores")
      ->capture_default_str();
  app.add_option("--seed", request.settings.seed, "seed of the proposals")->capture_default_str();
  app.add_option("--max-weights", request.settings.max_weights,
                 "try no network with more weights and biases than this (its cost per sample; 0: any size)")
      ->capture_default_str();
  app.add_option("--max-phase-mae-rise", request.settings.max_phase_mae_rise_points,
                 "slope-sign searches: points of pooled phase MAE a trial may lose against the base configuration "
                 "on the same folds; past them it ranks below every trial within them (default: no bound)")
      ->check(CLI::Range(0.0, 100.0));
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  if (app.count("--trials-per-round") == 0) {
    request.settings.trials_per_round = request.settings.jobs;
  }
  gaitdds::core::util::keep_freed_memory_for_reuse();
  try {
    return run(request);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gait-tune: %s\n", e.what());
    return 2;
  } catch (const offline::eval::CrossValidationError& e) {
    std::fprintf(stderr, "gait-tune: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-tune: %s\n", e.what());
    return 1;
  }
}
