// gait-eval: scores trained models, or the answers the services gave in a
// recorded session, on labelled recordings with the paper's protocol and
// prints them in the layout of its Table II (docs/training.md).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "figure.hpp"
#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/online/output_smoother.hpp"
#include "gaitdds/core/util/memory.hpp"
#include "gaitdds/offline/eval/estimate_check_rates.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/eval/recorded_answers.hpp"
#include "gaitdds/offline/eval/standstill_timing.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

enum Role { kEstimator, kClassifier, kBaseline, kRoles };
constexpr const char* kRoleNames[kRoles] = {"estimator", "classifier", "baseline"};

// All scores of one table column: steady gait and the excluded transitions, per model.
struct Column {
  std::string name;
  eval::ScoreAccumulator steady[kRoles];
  eval::ScoreAccumulator transitions[kRoles];

  void merge(const Column& other) {
    for (int r = 0; r < kRoles; ++r) {
      steady[r].merge(other.steady[r]);
      transitions[r].merge(other.transitions[r]);
    }
  }
};

struct Settings {
  std::size_t margin_samples;
  std::size_t normalization_margin_samples;
  double min_level_walking_s;
  bool columns_by_subject = false;
  training::NormalizationScope scope = training::NormalizationScope::Recording;
  double mode_smoothing_ms = 0.0;   // the classifiers' probabilities averaged over this long (0: per sample)
  double slope_smoothing_ms = 0.0;  // the estimator's slope averaged over this long (0: per sample)

  [[nodiscard]] double smoothing_ms_of(const model::Model& m) const {
    return m.kind == model::ModelKind::Estimator ? slope_smoothing_ms : mode_smoothing_ms;
  }
};

// The loaded models by role; a role without a model is empty.
using Models = std::optional<model::Model>[kRoles];

// The normalisation of each recording of a set for a model's features.
std::vector<signal::NormalizationStats> normalizations(const std::vector<formats::Recording>& recordings,
                                                       const std::vector<std::string>& paths, const model::Model& m,
                                                       const Settings& settings, training::NormalizationScope scope) {
  const auto min_samples = static_cast<std::size_t>(settings.min_level_walking_s * m.features.sample_rate_hz);
  return training::set_normalization_of_files(recordings, {paths.begin(), paths.end()}, m.features,
                                              settings.normalization_margin_samples, min_samples, scope);
}

// One column per recording of the set, every model scored.
std::vector<Column> evaluate_set(const std::vector<std::string>& paths, const Models& models,
                                 const Settings& settings) {
  std::vector<formats::Recording> recordings;
  std::vector<Column> columns;
  for (const auto& path : paths) {
    recordings.push_back(formats::read_recording(path));
    columns.push_back(Column{settings.columns_by_subject ? recordings.back().metadata.subject : path, {}, {}});
  }
  for (int r = 0; r < kRoles; ++r) {
    if (!models[r]) {
      continue;
    }
    const model::Model& m = *models[r];
    const std::vector<signal::NormalizationStats> stats =
        normalizations(recordings, paths, m, settings, settings.scope);
    for (std::size_t i = 0; i < recordings.size(); ++i) {
      const eval::ModelScores scores = eval::evaluate_model(
          m, recordings[i], stats[i], settings.margin_samples,
          online::smoothing_window_samples(settings.smoothing_ms_of(m), m.features.sample_rate_hz));
      columns[i].steady[r] = scores.steady;
      columns[i].transitions[r] = scores.transitions;
    }
  }
  return columns;
}

// A recording's column joins the column of the same name (its subject's, with
// --columns-by-subject) or starts a new one.
void add_test_column(std::vector<Column>& columns, Column column) {
  for (Column& existing : columns) {
    if (existing.name == column.name) {
      existing.merge(column);
      return;
    }
  }
  columns.push_back(std::move(column));
}

std::string cell(double value, double scale = 1.0) {
  if (std::isnan(value)) {
    return "-";
  }
  char text[24];
  std::snprintf(text, sizeof text, "%.2f", value * scale);
  return text;
}

// One row of the table: a label and a value taken from each column's scores.
template <typename Value>
void print_row(const char* label, const std::vector<const Column*>& columns, Value value) {
  std::printf("%-34s", label);
  for (const Column* c : columns) {
    std::printf(" %12s", value(*c).c_str());
  }
  std::printf("\n");
}

void print_table(const char* title, const std::vector<const Column*>& columns, bool transitions) {
  std::printf("\n%s\n%-34s", title, "");
  for (const Column* c : columns) {
    const std::string name = c->name.size() > 12 ? c->name.substr(c->name.size() - 12) : c->name;
    std::printf(" %12s", name.c_str());
  }
  std::printf("\n");
  const auto scores = [&](const Column& c, Role r) { return (transitions ? c.transitions[r] : c.steady[r]).scores(); };
  print_row("Gait phase  300 ms  MAE in %", columns,
            [&](const Column& c) { return cell(scores(c, kEstimator).phase_mae_percent); });
  print_row("Stair slope 300 ms  MAE in deg", columns,
            [&](const Column& c) { return cell(scores(c, kEstimator).slope_mae_deg); });
  print_row("Loc. mode   300 ms  accuracy in %", columns,
            [&](const Column& c) { return cell(scores(c, kClassifier).accuracy, 100.0); });
  print_row("Loc. mode   -       accuracy in %", columns,
            [&](const Column& c) { return cell(scores(c, kBaseline).accuracy, 100.0); });
  print_row("Slope sign on stairs  correct in %", columns,
            [&](const Column& c) { return cell(scores(c, kEstimator).slope_sign_accuracy, 100.0); });
  print_row("Gait phase  300 ms  RMSE in %", columns,
            [&](const Column& c) { return cell(scores(c, kEstimator).phase_rmse_percent); });
  print_row("Stair slope 300 ms  RMSE in deg", columns,
            [&](const Column& c) { return cell(scores(c, kEstimator).slope_rmse_deg); });
  print_row("samples (estimator)", columns,
            [&](const Column& c) { return std::to_string(scores(c, kEstimator).phase_samples); });
}

void print_confusion(const char* title, const eval::Scores& s) {
  std::printf("\nconfusion, %s (rows truth, columns predicted):\n%8s %8s %8s %8s\n", title, "", "LW", "SA", "SD");
  const char* names[] = {"LW", "SA", "SD"};
  for (std::size_t t = 0; t < 3; ++t) {
    std::printf("%8s %8zu %8zu %8zu\n", names[t], s.confusion[t][0], s.confusion[t][1], s.confusion[t][2]);
  }
}

void write_column_json(std::ostream& out, const Column& c) {
  out << "{\"name\": \"" << c.name << "\"";
  for (const auto& [kind, accumulators] : {std::pair{"steady", c.steady}, std::pair{"transitions", c.transitions}}) {
    out << ", \"" << kind << "\": {";
    for (int r = 0; r < kRoles; ++r) {
      out << (r ? ", " : "") << "\"" << kRoleNames[r] << "\": ";
      eval::write_scores_json(out, accumulators[r].scores());
    }
    out << "}";
  }
  out << "}";
}

struct FigureRequest {
  std::string svg_path;
  std::string recording_path;  // default: the first test recording
  double from_s = 0.0;
  double to_s = 30.0;
};

gaitdds::tools::FigureAnswers answers_of_models(const formats::Recording& recording, const std::string& path,
                                                const Models& models, const Settings& settings) {
  gaitdds::tools::FigureModels figure_models;
  std::optional<gaitdds::tools::NormalizedModel>* slots[kRoles] = {&figure_models.estimator, &figure_models.classifier,
                                                                   &figure_models.baseline};
  for (int r = 0; r < kRoles; ++r) {
    if (models[r]) {
      *slots[r] = gaitdds::tools::NormalizedModel{
          &*models[r],
          normalizations({recording}, {path}, *models[r], settings, training::NormalizationScope::Recording).front()};
    }
  }
  return gaitdds::tools::model_answers(recording, figure_models);
}

// Everything the command line asks for.
struct Request {
  std::string model_paths[kRoles];
  std::vector<std::string> train, validation, test;
  Settings settings{eval::kPaperTransitionMarginSamples, eval::kPaperTransitionMarginSamples, 5.0};
  std::optional<std::size_t> normalization_margin;
  std::string normalization = "recording";
  std::string json_path;
  std::string recorded_estimates;
  FigureRequest figure;
  bool estimate_checks = false;
  bool standstill = false;
  online::StandstillConfig standstill_config;
};

void add_options(CLI::App& app, Request& r) {
  app.add_option("--estimator", r.model_paths[kEstimator], "gait phase / slope model file");
  app.add_option("--classifier", r.model_paths[kClassifier], "mode classifier model file (300 ms window)");
  app.add_option("--baseline", r.model_paths[kBaseline], "mode classifier without time history");
  app.add_option("--train", r.train, "recordings of the training subjects (a Train column)");
  app.add_option("--validation", r.validation, "recordings of the validation subjects (a Val column)");
  app.add_option("test", r.test, "test recordings: a Test column and one column each")->required();
  app.add_option("--margin-samples", r.settings.margin_samples, "samples excluded before and after each mode change")
      ->capture_default_str();
  app.add_option("--min-level-walking-s", r.settings.min_level_walking_s, "level walking needed for normalisation")
      ->capture_default_str();
  app.add_option(
      "--normalization-margin-samples", r.normalization_margin,
      "level walking this close to a mode change stays out of the normalisation (default: --margin-samples)");
  app.add_option("--normalization", r.normalization,
                 "recording: each by its own level walking (the paper); device: by all level walking of its subject "
                 "and device in the set (the figure always uses its own)")
      ->check(CLI::IsMember({"recording", "device"}))
      ->capture_default_str();
  app.add_flag("--columns-by-subject", r.settings.columns_by_subject,
               "one test column per subject (metadata 'subject') instead of one per recording");
  app.add_option("--mode-smoothing-ms", r.settings.mode_smoothing_ms,
                 "score the classifiers' mode probabilities averaged over this long, as the classifier service's "
                 "mode_smoothing_ms does (0: per sample)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--slope-smoothing-ms", r.settings.slope_smoothing_ms,
                 "score the estimator's slope averaged over this long, as the estimator service's "
                 "slope_smoothing_ms does (0: per sample)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--json", r.json_path, "also write every score as JSON");
  app.add_option("--recorded-estimates", r.recorded_estimates,
                 "score (and draw) the answers the services gave in a live session (gait-export --estimates) "
                 "against the one test recording, a labelled export of the same session; models are optional then");
  app.add_option("--figure", r.figure.svg_path, "draw estimates against the truth over time (SVG, Figures 3/4)");
  app.add_option("--figure-recording", r.figure.recording_path, "recording to draw (default: the first test one)");
  app.add_option("--figure-from-s", r.figure.from_s, "start of the drawn stretch")->capture_default_str();
  app.add_option("--figure-to-s", r.figure.to_s, "end of the drawn stretch")->capture_default_str();
  app.add_flag("--estimate-checks", r.estimate_checks,
               "also count how often the services' plausibility checks (default bounds) would refuse the estimator's "
               "and classifier's answers on the test recordings (docs/safety.md)");
  app.add_flag("--standstill", r.standstill,
               "also measure the standstill detector on the test recordings: how long after the leg comes to rest "
               "walking answers still go down, and how many walking samples it calls standing (docs/safety.md)");
  app.add_option("--standstill-threshold-radps", r.standstill_config.gyro_threshold_radps,
                 "the detector's rate threshold for --standstill")
      ->capture_default_str();
  app.add_option("--standstill-quiet-s", r.standstill_config.quiet_duration_s,
                 "the longest the rate must stay below it, for --standstill")
      ->capture_default_str();
  app.add_option("--standstill-min-quiet-s", r.standstill_config.min_quiet_s,
                 "the shortest the rate must stay below it, for --standstill")
      ->capture_default_str();
  app.add_option("--standstill-pause-factor", r.standstill_config.pause_factor,
                 "how much longer than the recent stance pauses, for --standstill")
      ->capture_default_str();
  app.add_option("--standstill-pause-memory-s", r.standstill_config.pause_memory_s,
                 "how fast a stance pause is forgotten, for --standstill")
      ->capture_default_str();
}

// A request that cannot run: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void load_models(const Request& request, Models& models) {
  try {
    for (int r = 0; r < kRoles; ++r) {
      if (!request.model_paths[r].empty()) {
        models[r] = model::load_model(request.model_paths[r]);
        const model::ModelKind needed = r == kEstimator ? model::ModelKind::Estimator : model::ModelKind::Classifier;
        if (models[r]->kind != needed) {
          throw UsageError(request.model_paths[r] + ": kind: the model is '" + model::to_string(models[r]->kind) +
                           "', --" + kRoleNames[r] + " needs '" + model::to_string(needed) + "'");
        }
      }
    }
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  if (!models[kEstimator] && !models[kClassifier] && !models[kBaseline] && request.recorded_estimates.empty()) {
    throw UsageError("give at least one of --estimator, --classifier, --baseline, --recorded-estimates");
  }
}

[[nodiscard]] bool any_model(const Models& models) {
  return std::any_of(std::begin(models), std::end(models), [](const auto& m) { return m.has_value(); });
}

formats::EstimateTable load_recorded_estimates(const std::string& path) {
  try {
    return formats::read_estimate_table(path);
  } catch (const formats::EstimateTableError& e) {
    throw UsageError(e.what());
  }
}

std::string count_by_status(const std::array<std::size_t, formats::kEstimateStatusNames.size()>& counts) {
  std::string text;
  for (std::size_t k = counts.size(); k-- > 0;) {
    if (counts[k] != 0) {
      text += (text.empty() ? "" : ", ") + std::to_string(counts[k]) + " " + formats::kEstimateStatusNames[k];
    }
  }
  return text.empty() ? "none" : text;
}

// The services' valid answers against the labels, as the tables above score
// models; returns them as a column for the JSON.
Column print_recorded_scores(const Request& request, const formats::Recording& recording,
                             const formats::EstimateTable& table) {
  const eval::RecordedAnswerScores s = eval::score_recorded_answers(table, recording, request.settings.margin_samples);
  Column column{"recorded", {}, {}};
  column.steady[kEstimator] = s.phase.steady;
  column.transitions[kEstimator] = s.phase.transitions;
  column.steady[kClassifier] = s.mode.steady;
  column.transitions[kClassifier] = s.mode.transitions;
  std::printf("\nRecorded answers %s against %s (only answers marked valid are scored):\n",
              request.recorded_estimates.c_str(), request.test.front().c_str());
  print_table("Steady gait:", {&column}, false);
  print_table("Transitions:", {&column}, true);
  print_confusion("recorded, steady", s.mode.steady.scores());
  std::printf("\n%-34s %zu (%zu at times the recording has no sample at)\n", "answers", s.answers, s.unmatched);
  std::printf("%-34s %s\n", "gait/phase by status", count_by_status(s.phase_status).c_str());
  std::printf("%-34s %s\n", "gait/mode by status", count_by_status(s.mode_status).c_str());
  std::printf(
      "%-34s %zu of %zu (%s %%)\n", "steady gait with both valid", s.steady_gait_answered_valid, s.steady_gait_samples,
      s.steady_gait_samples == 0
          ? "-"
          : cell(static_cast<double>(s.steady_gait_answered_valid) / static_cast<double>(s.steady_gait_samples), 100.0)
                .c_str());
  return column;
}

// The set columns (Train, Val, Test, as given) and one column per test recording or subject.
struct Columns {
  std::vector<Column> sets;
  std::vector<Column> tests;

  [[nodiscard]] std::vector<const Column*> all() const {
    std::vector<const Column*> columns;
    for (const auto* group : {&sets, &tests}) {
      for (const Column& c : *group) {
        columns.push_back(&c);
      }
    }
    return columns;
  }
};

Columns evaluate_all(const Request& request, const Models& models) {
  Columns columns;
  for (const auto& [name, paths] :
       {std::pair{"Train", &request.train}, std::pair{"Val", &request.validation}, std::pair{"Test", &request.test}}) {
    if (paths->empty()) {
      continue;
    }
    Column set{name, {}, {}};
    for (Column& column : evaluate_set(*paths, models, request.settings)) {
      set.merge(column);
      if (paths == &request.test) {
        add_test_column(columns.tests, std::move(column));
      }
    }
    columns.sets.push_back(std::move(set));
  }
  return columns;
}

// One line on the test set's labelled changes: how many, how long until
// `followed_when` (median, 90th percentile), how many never.
void print_changes(const char* changes_of, const char* averaged, double smoothing_ms, const char* followed_when,
                   const eval::Scores& changes) {
  std::printf(
      "%s, Test (%s averaged over %.0f ms; 0: per sample): %zu, %s after a median of %.0f ms (90th percentile "
      "%.0f ms), %zu never\n",
      changes_of, averaged, smoothing_ms, changes.mode_changes, followed_when, changes.mode_change_delay_median_ms,
      changes.mode_change_delay_p90_ms, changes.mode_changes_missed);
}

void print_report(const Columns& columns, const Models& models, const Settings& settings) {
  char steady_title[160];
  std::snprintf(steady_title, sizeof steady_title,
                "Steady gait (samples more than %zu from a labelled mode change), as the paper's Table II:",
                settings.margin_samples);
  print_table(steady_title, columns.all(), false);
  print_table("Transitions (the samples excluded above):", columns.all(), true);
  const Column& test_set = columns.sets.back();
  if (models[kClassifier]) {
    print_confusion("classifier, Test, steady", test_set.steady[kClassifier].scores());
    print_changes("mode changes, classifier", "probabilities", settings.mode_smoothing_ms, "the new mode predicted",
                  test_set.transitions[kClassifier].scores());
  }
  if (models[kEstimator]) {
    print_changes("changes into stairs, estimator", "slope", settings.slope_smoothing_ms,
                  "the slope halfway to the stairs'", test_set.transitions[kEstimator].scores());
  }
  if (models[kBaseline]) {
    print_confusion("baseline, Test, steady", test_set.steady[kBaseline].scores());
  }
}

void write_json(const Columns& columns, std::size_t margin_samples, const std::filesystem::path& path) {
  io::write_file_atomically(path, [&](std::ostream& out) {
    out << "{\"margin_samples\": " << margin_samples << ", \"columns\": [";
    const std::vector<const Column*> all = columns.all();
    for (std::size_t i = 0; i < all.size(); ++i) {
      out << (i ? ", " : "");
      write_column_json(out, *all[i]);
    }
    out << "]}\n";
  });
}

// The q-quantile of the values as a table cell ("-" when there are none).
std::string quantile_cell(std::vector<double> values, double q) {
  if (values.empty()) {
    return "-";
  }
  std::sort(values.begin(), values.end());
  return cell(values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))]);
}

std::string percent(std::size_t n, std::size_t of) {
  return of == 0 ? std::string("-") : cell(static_cast<double>(n) / static_cast<double>(of), 100.0);
}

void print_disagreements(const eval::CheckRates& total, const online::EstimateBounds& bounds) {
  std::printf("\nMode and slope disagree (answers that pass every check, %% of them):\n");
  const auto passed = [](const eval::CheckCounts& c) { return c.answers - c.refused; };
  const std::pair<online::ModeSlopeDisagreement, const char*> kinds[] = {
      {online::ModeSlopeDisagreement::kAscentWithDownSlope, "stair ascent, slope < -%g deg"},
      {online::ModeSlopeDisagreement::kDescentWithUpSlope, "stair descent, slope > +%g deg"},
      {online::ModeSlopeDisagreement::kLevelWithSlope, "level walking, |slope| > %g deg"}};
  for (const auto& [kind, format] : kinds) {
    const auto k = static_cast<std::size_t>(kind);
    char name[64];
    std::snprintf(name, sizeof name, format,
                  kind == online::ModeSlopeDisagreement::kLevelWithSlope ? bounds.level_walking_max_slope_deg
                                                                         : bounds.disagreement_slope_deg);
    std::printf("%-40s %12s %12s\n", name, percent(total.steady.by_disagreement[k], passed(total.steady)).c_str(),
                percent(total.transitions.by_disagreement[k], passed(total.transitions)).c_str());
  }
  const eval::Scores s = total.steady.disagreeing.scores();
  const eval::Scores t = total.transitions.disagreeing.scores();
  std::printf("%-40s %12s %12s\n", "disagreeing: mode accuracy in %", cell(s.accuracy, 100.0).c_str(),
              cell(t.accuracy, 100.0).c_str());
  std::printf("%-40s %12s %12s\n", "disagreeing: slope MAE in deg", cell(s.slope_mae_deg).c_str(),
              cell(t.slope_mae_deg).c_str());
  std::printf("%-40s %12s %12s\n", "disagreeing: phase MAE in %", cell(s.phase_mae_percent).c_str(),
              cell(t.phase_mae_percent).c_str());
}

void print_check_rates(const Request& request, const Models& models) {
  std::vector<formats::Recording> recordings;
  for (const std::string& path : request.test) {
    recordings.push_back(formats::read_recording(path));
  }
  const model::Model& estimator = *models[kEstimator];
  const model::Model& classifier = *models[kClassifier];
  const auto estimator_stats =
      normalizations(recordings, request.test, estimator, request.settings, request.settings.scope);
  const auto classifier_stats =
      normalizations(recordings, request.test, classifier, request.settings, request.settings.scope);
  const online::EstimateBounds bounds;
  eval::CheckRates total;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const eval::CheckRates rates =
        eval::estimate_check_rates(estimator, classifier, recordings[i], estimator_stats[i], classifier_stats[i],
                                   request.settings.margin_samples, bounds);
    total.steady.merge(rates.steady);
    total.transitions.merge(rates.transitions);
  }
  std::printf("\nPlausibility checks with the default bounds, Test (answers refused, %% of answers):\n");
  std::printf("%-40s %12s %12s\n", "", "steady", "transitions");
  for (std::size_t bit = 7; bit <= 11; ++bit) {
    const std::string name = online::describe_failed_checks(static_cast<std::uint16_t>(1U << bit));
    std::printf("%-40s %12s %12s\n", name.c_str(),
                percent(total.steady.by_bit.counts()[bit], total.steady.answers).c_str(),
                percent(total.transitions.by_bit.counts()[bit], total.transitions.answers).c_str());
  }
  std::printf("%-40s %12s %12s\n", "any", percent(total.steady.refused, total.steady.answers).c_str(),
              percent(total.transitions.refused, total.transitions.answers).c_str());
  std::printf("%-40s %12zu %12zu\n", "answers", total.steady.answers, total.transitions.answers);
  for (const auto& [name, group] :
       {std::pair{"passed", &eval::CheckCounts::passed}, std::pair{"refused", &eval::CheckCounts::refused_scores}}) {
    const eval::Scores s = (total.steady.*group).scores();
    const eval::Scores t = (total.transitions.*group).scores();
    std::printf("%-40s %12s %12s\n", (std::string(name) + ": phase MAE in %").c_str(),
                cell(s.phase_mae_percent).c_str(), cell(t.phase_mae_percent).c_str());
    std::printf("%-40s %12s %12s\n", (std::string(name) + ": slope MAE in deg").c_str(), cell(s.slope_mae_deg).c_str(),
                cell(t.slope_mae_deg).c_str());
    std::printf("%-40s %12s %12s\n", (std::string(name) + ": mode accuracy in %").c_str(),
                cell(s.accuracy, 100.0).c_str(), cell(t.accuracy, 100.0).c_str());
  }
  print_disagreements(total, bounds);
  for (const auto& [name, steady, transitions] :
       {std::tuple{"phase vector norm", &total.steady.phase_vector_norms, &total.transitions.phase_vector_norms},
        std::tuple{"top mode probability", &total.steady.top_probabilities, &total.transitions.top_probabilities}}) {
    for (const double q : {0.001, 0.01, 0.05, 0.5}) {
      char label[64];
      std::snprintf(label, sizeof label, "%s, %g %% quantile", name, 100.0 * q);
      std::printf("%-40s %12s %12s\n", label, quantile_cell(*steady, q).c_str(),
                  quantile_cell(*transitions, q).c_str());
    }
  }
}

void print_standstill_timing(const Request& request) {
  eval::StandstillTiming total;
  for (const std::string& path : request.test) {
    total.merge(eval::standstill_timing(formats::read_recording(path), request.standstill_config,
                                        request.settings.margin_samples));
  }
  const online::StandstillConfig& c = request.standstill_config;
  std::printf("\nStandstill detector (|rate| < %g rad/s for %g x the recent stance pauses, %g-%g s), Test:\n",
              c.gyro_threshold_radps, c.pause_factor, c.min_quiet_s, c.quiet_duration_s);
  const std::vector<double>& lags = total.stop_lags_s;
  std::printf("%-52s %zu (%zu never detected)\n", "stops (walking, then >= 1 s at rest)",
              lags.size() + total.stops_never_detected, total.stops_never_detected);
  std::printf("%-52s %s / %s / %s\n", "rest onset -> standing, s: median / 90 % / max",
              quantile_cell(lags, 0.5).c_str(), quantile_cell(lags, 0.9).c_str(), quantile_cell(lags, 1.0).c_str());
  const std::vector<double>& runs = total.walking_quiet_runs_s;
  std::printf("%-52s %s / %s / %s (%zu runs)\n", "quiet runs in steady walking, s: 50 % / 99 % / max",
              quantile_cell(runs, 0.5).c_str(), quantile_cell(runs, 0.99).c_str(), quantile_cell(runs, 1.0).c_str(),
              runs.size());
  std::printf("%-52s %zu of %zu (%s %%)\n", "steady walking samples called standing", total.walking_called_standing,
              total.walking_samples, percent(total.walking_called_standing, total.walking_samples).c_str());
  std::printf("%-52s %zu of %zu (%s %%)\n", "... taken for a backwards swing (mounting)",
              total.walking_swinging_backwards, total.walking_samples,
              percent(total.walking_swinging_backwards, total.walking_samples).c_str());
}

int run(Request& request) {
  request.settings.normalization_margin_samples =
      request.normalization_margin.value_or(request.settings.margin_samples);
  request.settings.scope = *training::parse_normalization_scope(request.normalization);
  FigureRequest& figure = request.figure;
  if (figure.recording_path.empty()) {
    figure.recording_path = request.test.front();
  }
  if (!(figure.to_s > figure.from_s)) {
    throw UsageError("--figure-to-s must be after --figure-from-s");
  }
  if (!request.recorded_estimates.empty() && request.test.size() != 1) {
    throw UsageError("--recorded-estimates: give exactly one test recording, the labelled export of the session");
  }
  Models models;
  load_models(request, models);
  std::optional<formats::EstimateTable> recorded;
  if (!request.recorded_estimates.empty()) {
    recorded = load_recorded_estimates(request.recorded_estimates);
  }
  Columns columns;
  if (any_model(models)) {
    columns = evaluate_all(request, models);
    print_report(columns, models, request.settings);
  }
  if (recorded) {
    columns.tests.push_back(print_recorded_scores(request, formats::read_recording(request.test.front()), *recorded));
  }
  if (!request.json_path.empty()) {
    write_json(columns, request.settings.margin_samples, request.json_path);
  }
  if (request.estimate_checks) {
    if (!models[kEstimator] || !models[kClassifier]) {
      throw UsageError("--estimate-checks needs --estimator and --classifier");
    }
    print_check_rates(request, models);
  }
  if (request.standstill) {
    print_standstill_timing(request);
  }
  if (!figure.svg_path.empty()) {
    const formats::Recording recording = formats::read_recording(figure.recording_path);
    const gaitdds::tools::FigureAnswers answers =
        recorded ? gaitdds::tools::recorded_answers(recording, *recorded,
                                                    "services' valid answers in " + request.recorded_estimates)
                 : answers_of_models(recording, figure.recording_path, models, request.settings);
    plot::write_svg(
        gaitdds::tools::prediction_figure(recording, std::filesystem::path(figure.recording_path).filename().string(),
                                          answers, figure.from_s, figure.to_s),
        figure.svg_path);
    std::printf("\nwrote %s (%s, %.1f-%.1f s)\n", figure.svg_path.c_str(), figure.recording_path.c_str(), figure.from_s,
                figure.to_s);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-eval: gait phase MAE (circular), slope MAE and mode accuracy of trained models in the layout\n"
      "of the paper's Table II. Each recording is normalised by its own level walking; samples within\n"
      "--margin-samples of a labelled mode change are scored separately (the paper excludes 258 = 1.29 s)."};
  Request request;
  add_options(app, request);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  util::keep_freed_memory_for_reuse();
  try {
    return run(request);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gait-eval: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-eval: %s\n", e.what());
    return 1;
  }
}
