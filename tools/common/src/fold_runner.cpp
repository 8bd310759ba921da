#include "gaitdds/tools/fold_runner.hpp"

#include <chrono>
#include <cstdio>
#include <span>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/online/output_smoother.hpp"
#include "gaitdds/offline/eval/mode_slope_fusion.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_model.hpp"
#include "gaitdds/offline/training/training_log.hpp"
#include "gaitdds/offline/training/training_sets.hpp"

namespace gaitdds::tools::crossval {

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

struct TrainedOrKept {
  model::Model model;
  bool trained_now = false;  // false: kept from an earlier run
  bool interrupted = false;
};

TrainedOrKept train_or_keep(const training::TrainConfig& config, bool keep_existing,
                            const std::atomic<bool>& stop_requested) {
  if (keep_existing && std::filesystem::exists(config.output)) {
    return {model::load_model(config.output), false, false};
  }
  training::TrainingSets sets = training::load_training_sets(config, {});
  training::TrainingLogWriter log(config.log);
  training::TrainingHooks hooks;
  hooks.on_epoch = [&log](const training::EpochReport& r) { (void)log.add(r); };
  hooks.stop_requested = [&stop_requested] { return stop_requested.load(); };
  training::TrainedModel trained =
      training::train_model(config, std::move(sets.train), std::move(sets.validation), hooks);
  if (trained.result.interrupted || trained.result.best_epoch == 0) {
    return {std::move(trained.model), false, true};
  }
  for (const auto& p : config.train) {
    trained.model.training.data.push_back(p.filename().string());
  }
  model::save_model(trained.model, config.output);
  return {std::move(trained.model), true, false};
}

// The subject's recordings as the sensor under the test conditions would have recorded them.
std::vector<formats::Recording> test_recordings(const eval::SubjectRecordings& subject,
                                                const eval::TestConditions& conditions) {
  std::vector<formats::Recording> recordings;
  for (const auto& path : subject.paths) {
    recordings.push_back(eval::apply_test_conditions(conditions, formats::read_recording(path)));
  }
  return recordings;
}

// Each test recording's normalisation, as the configuration trains (the
// level walking under the same conditions: the calibration walk of a sensor
// mounted that way).
std::vector<signal::NormalizationStats> test_normalization(const model::Model& model,
                                                           const training::TrainConfig& config,
                                                           const eval::SubjectRecordings& subject,
                                                           const std::vector<formats::Recording>& recordings) {
  const auto min_samples = static_cast<std::size_t>(config.min_level_walking_s * model.features.sample_rate_hz);
  return training::set_normalization_of_files(recordings, subject.paths, model.features,
                                              config.normalization_margin_samples, min_samples, config.normalization);
}

std::size_t smoothing_samples(double smoothing_ms, const model::Model& model) {
  return core::online::smoothing_window_samples(smoothing_ms, model.features.sample_rate_hz);
}

// What a role's outputs are averaged over before scoring: the classifiers'
// probabilities, the estimator's slope.
double smoothing_ms_of(const FoldSettings& settings, Role role) {
  return role == kEstimator ? settings.slope_smoothing_ms : settings.mode_smoothing_ms;
}

// The test recordings scored by the members' averaged outputs (one member:
// the model as it is).
eval::ModelScores score_subject(std::span<const model::Model> members, const training::TrainConfig& config,
                                const eval::SubjectRecordings& subject,
                                const std::vector<formats::Recording>& recordings, std::size_t margin_samples,
                                double smoothing_ms) {
  const model::Model& m = members.front();
  const std::vector<signal::NormalizationStats> stats = test_normalization(m, config, subject, recordings);
  eval::ModelScores total;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const eval::ModelScores s =
        eval::evaluate_ensemble(members, recordings[i], stats[i], margin_samples, smoothing_samples(smoothing_ms, m));
    total.steady.merge(s.steady);
    total.transitions.merge(s.transitions);
  }
  return total;
}

// What the classifier and the estimator both answered on the test recordings.
std::vector<eval::ModeSlopeAnswer> answer_subject(const std::vector<model::Model>& classifiers,
                                                  const training::TrainConfig& classifier_config,
                                                  const std::vector<model::Model>& estimators,
                                                  const training::TrainConfig& estimator_config,
                                                  const eval::SubjectRecordings& subject,
                                                  const std::vector<formats::Recording>& recordings,
                                                  const FoldSettings& settings) {
  const auto classifier_stats = test_normalization(classifiers.front(), classifier_config, subject, recordings);
  const auto estimator_stats = test_normalization(estimators.front(), estimator_config, subject, recordings);
  std::vector<eval::ModeSlopeAnswer> answers;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const std::vector<eval::ModeSlopeAnswer> some = eval::answer_mode_and_slope(
        classifiers, classifier_stats[i], estimators, estimator_stats[i], recordings[i], settings.margin_samples,
        smoothing_samples(settings.mode_smoothing_ms, classifiers.front()));
    answers.insert(answers.end(), some.begin(), some.end());
  }
  return answers;
}

}  // namespace

std::filesystem::path fold_model_path(const std::filesystem::path& out_dir, const std::string& subject, Role role) {
  return out_dir / ("fold-" + subject) / (std::string(kRoleNames[role]) + ".model");
}

FoldResult run_fold(const FoldSettings& settings, const std::vector<eval::SubjectRecordings>& subjects,
                    std::size_t test_index, const std::atomic<bool>& stop_requested, const Progress& progress) {
  const eval::SubjectRecordings& subject = subjects[test_index];
  FoldResult result;
  result.subject = subject.subject;
  std::filesystem::create_directories(settings.out_dir / ("fold-" + subject.subject));
  const std::vector<formats::Recording> tests = test_recordings(subject, settings.test_conditions);
  std::array<std::vector<model::Model>, kRoles> members_of_role;
  std::array<training::TrainConfig, kRoles> config_of_role;
  for (std::size_t r = 0; r < kRoles; ++r) {
    if (stop_requested) {
      result.interrupted = true;  // a role left out is not a score
      break;
    }
    if (!settings.configs[r]) {
      continue;
    }
    const auto role = static_cast<Role>(r);
    training::TrainConfig config = *settings.configs[r];
    const eval::FoldSplit split =
        eval::leave_one_subject_out(subjects, test_index, config.kind(), settings.validation_subjects);
    config.train = split.train;
    config.validation = split.validation;
    config.output = fold_model_path(settings.out_dir, subject.subject, role);
    config.log = config.output.string() + ".train.csv";
    config.model_id += "-without-" + subject.subject;
    config.options.threads = 1;
    if (settings.max_epochs > 0) {
      config.options.max_epochs = settings.max_epochs;
    }
    const auto start = std::chrono::steady_clock::now();
    TrainedOrKept model = train_or_keep(config, settings.keep_existing_models, stop_requested);
    if (model.interrupted) {
      result.interrupted = true;
      break;
    }
    result.kept_epoch[r] = model.model.training.best_epoch;
    result.validation_subjects[r] = split.validation_subjects;
    const bool trained_now = model.trained_now;
    std::vector<model::Model> members{std::move(model.model)};
    for (const std::filesystem::path& other : settings.ensemble_dirs) {
      members.push_back(model::load_model(fold_model_path(other, subject.subject, role)));
    }
    result.scores[r] =
        score_subject(members, config, subject, tests, settings.margin_samples, smoothing_ms_of(settings, role));
    members_of_role[r] = std::move(members);
    config_of_role[r] = std::move(config);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[200];
    std::snprintf(line, sizeof line, "fold %s: %s %s in %.0f s", subject.subject.c_str(), kRoleNames[r],
                  trained_now ? ("trained, kept epoch " + std::to_string(result.kept_epoch[r])).c_str()
                              : "kept from an earlier run",
                  seconds);
    progress(line);
  }
  if (settings.fuse_mode_with_slope && !result.interrupted) {
    result.mode_slope_answers =
        answer_subject(members_of_role[kClassifier], config_of_role[kClassifier], members_of_role[kEstimator],
                       config_of_role[kEstimator], subject, tests, settings);
  }
  return result;
}

}  // namespace gaitdds::tools::crossval
