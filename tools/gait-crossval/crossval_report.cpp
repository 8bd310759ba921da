#include "crossval_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "gaitdds/core/io/atomic_file.hpp"

namespace gaitdds::tools::crossval {

namespace {

using offline::eval::ScoreAccumulator;
using offline::eval::Scores;

constexpr const char* kFusedName = "classifier_with_slope";

// One table row: which role's scores (or, when `fused`, those of the modes
// decided by the classifier and the estimator's slope together), and the
// figure taken from them.
struct Row {
  const char* label;
  Role role;
  bool transitions;
  std::function<double(const Scores&)> value;
  double scale;  // 100 for shares shown in %
  bool fused = false;
};

double share_of_changes_missed(const Scores& s) {
  return s.mode_changes == 0 ? std::nan("")
                             : static_cast<double>(s.mode_changes_missed) / static_cast<double>(s.mode_changes);
}

const std::vector<Row>& network_rows() {
  static const std::vector<Row> table = {
      {"Gait phase  MAE in %", kEstimator, false, [](const Scores& s) { return s.phase_mae_percent; }, 1.0},
      {"Stair slope MAE in deg", kEstimator, false, [](const Scores& s) { return s.slope_mae_deg; }, 1.0},
      {"Slope sign on stairs in %", kEstimator, false, [](const Scores& s) { return s.slope_sign_accuracy; }, 100.0},
      {"Loc. mode 300 ms accuracy in %", kClassifier, false, [](const Scores& s) { return s.accuracy; }, 100.0},
      {"  balanced accuracy in %", kClassifier, false, [](const Scores& s) { return s.balanced_accuracy; }, 100.0},
      {"  recall LW in %", kClassifier, false, [](const Scores& s) { return s.recall[0]; }, 100.0},
      {"  recall SA in %", kClassifier, false, [](const Scores& s) { return s.recall[1]; }, 100.0},
      {"  recall SD in %", kClassifier, false, [](const Scores& s) { return s.recall[2]; }, 100.0},
      {"Loc. mode no history accuracy %", kBaseline, false, [](const Scores& s) { return s.accuracy; }, 100.0},
      {"  balanced accuracy in %", kBaseline, false, [](const Scores& s) { return s.balanced_accuracy; }, 100.0},
      {"samples (estimator)", kEstimator, false, [](const Scores& s) { return static_cast<double>(s.phase_samples); },
       1.0},
      {"samples (classifier)", kClassifier, false, [](const Scores& s) { return static_cast<double>(s.mode_samples); },
       1.0},
      {"Gait phase  MAE in %", kEstimator, true, [](const Scores& s) { return s.phase_mae_percent; }, 1.0},
      {"Slope sign on stairs in %", kEstimator, true, [](const Scores& s) { return s.slope_sign_accuracy; }, 100.0},
      {"Into stairs, slope halfway: ms", kEstimator, true,
       [](const Scores& s) { return s.mode_change_delay_median_ms; }, 1.0},
      {"  90th percentile of delay ms", kEstimator, true, [](const Scores& s) { return s.mode_change_delay_p90_ms; },
       1.0},
      {"  share missed in %", kEstimator, true, share_of_changes_missed, 100.0},
      {"changes into stairs (estimator)", kEstimator, true,
       [](const Scores& s) { return static_cast<double>(s.mode_changes); }, 1.0},
      {"Loc. mode 300 ms accuracy in %", kClassifier, true, [](const Scores& s) { return s.accuracy; }, 100.0},
      {"Loc. mode no history accuracy %", kBaseline, true, [](const Scores& s) { return s.accuracy; }, 100.0},
      {"Mode changes, 300 ms: delay ms", kClassifier, true,
       [](const Scores& s) { return s.mode_change_delay_median_ms; }, 1.0},
      {"  90th percentile of delay ms", kClassifier, true, [](const Scores& s) { return s.mode_change_delay_p90_ms; },
       1.0},
      {"  share missed in %", kClassifier, true, share_of_changes_missed, 100.0},
      {"changes (classifier)", kClassifier, true, [](const Scores& s) { return static_cast<double>(s.mode_changes); },
       1.0},
  };
  return table;
}

const std::vector<Row>& fused_rows() {
  static const std::vector<Row> table = {
      {"Mode with the slope, accuracy %", kClassifier, false, [](const Scores& s) { return s.accuracy; }, 100.0, true},
      {"  balanced accuracy in %", kClassifier, false, [](const Scores& s) { return s.balanced_accuracy; }, 100.0,
       true},
      {"  recall LW in %", kClassifier, false, [](const Scores& s) { return s.recall[0]; }, 100.0, true},
      {"  recall SA in %", kClassifier, false, [](const Scores& s) { return s.recall[1]; }, 100.0, true},
      {"  recall SD in %", kClassifier, false, [](const Scores& s) { return s.recall[2]; }, 100.0, true},
      {"Mode with the slope, accuracy %", kClassifier, true, [](const Scores& s) { return s.accuracy; }, 100.0, true},
      {"  delay at mode changes ms", kClassifier, true, [](const Scores& s) { return s.mode_change_delay_median_ms; },
       1.0, true},
  };
  return table;
}

bool has_fused_scores(const std::vector<FoldResult>& folds) {
  return !folds.empty() &&
         std::all_of(folds.begin(), folds.end(), [](const FoldResult& f) { return f.fused_mode_scores.has_value(); });
}

// The networks' rows, with the fused ones among them when there are fused
// scores: steady gait first, then transitions.
std::vector<Row> rows(const std::vector<FoldResult>& folds) {
  std::vector<Row> table = network_rows();
  if (has_fused_scores(folds)) {
    table.insert(table.end(), fused_rows().begin(), fused_rows().end());
    std::stable_partition(table.begin(), table.end(), [](const Row& r) { return !r.transitions; });
  }
  return table;
}

const offline::eval::ModelScores& model_scores(const FoldResult& f, const Row& row) {
  return row.fused ? *f.fused_mode_scores : f.scores[row.role];
}

Scores fold_scores(const FoldResult& f, const Row& row) {
  const offline::eval::ModelScores& m = model_scores(f, row);
  return (row.transitions ? m.transitions : m.steady).scores();
}

Scores pooled_scores(const std::vector<FoldResult>& folds, const Row& row) {
  ScoreAccumulator pooled;
  for (const FoldResult& f : folds) {
    const offline::eval::ModelScores& m = model_scores(f, row);
    pooled.merge(row.transitions ? m.transitions : m.steady);
  }
  return pooled.scores();
}

Scores pooled_scores(const std::vector<FoldResult>& folds, Role role, bool transitions) {
  return pooled_scores(folds, Row{"", role, transitions, {}, 1.0});
}

Scores pooled_fused_scores(const std::vector<FoldResult>& folds, bool transitions) {
  return pooled_scores(folds, Row{"", kClassifier, transitions, {}, 1.0, true});
}

struct Spread {
  double mean = std::nan("");
  double sd = std::nan("");
};

// Over the folds where the row has a value (a subject without phase labels has none).
Spread spread(const std::vector<FoldResult>& folds, const Row& row) {
  std::vector<double> values;
  for (const FoldResult& f : folds) {
    const double v = row.value(fold_scores(f, row));
    if (std::isfinite(v)) {
      values.push_back(v);
    }
  }
  Spread s;
  if (values.empty()) {
    return s;
  }
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (const double v : values) {
      squares += (v - s.mean) * (v - s.mean);
    }
    s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return s;
}

bool is_count(const Row& row) {
  const std::string label(row.label);
  return label.starts_with("samples") || label.starts_with("changes");
}

std::string cell(double v, const Row& row) {
  if (std::isnan(v)) {
    return "-";
  }
  char text[32];
  std::snprintf(text, sizeof text, is_count(row) ? "%.0f" : "%.2f", v * row.scale);
  return text;
}

void print_confusion(const char* title, const Scores& s) {
  std::printf("\nconfusion, %s, all subjects pooled (rows truth, columns predicted):\n%8s %8s %8s %8s\n", title, "",
              "LW", "SA", "SD");
  const char* names[] = {"LW", "SA", "SD"};
  for (std::size_t t = 0; t < 3; ++t) {
    std::printf("%8s %8zu %8zu %8zu\n", names[t], s.confusion[t][0], s.confusion[t][1], s.confusion[t][2]);
  }
}

std::string smoothing(double smoothing_ms) {
  if (smoothing_ms <= 0.0) {
    return "per sample";
  }
  char text[48];
  std::snprintf(text, sizeof text, "averaged over %g ms", smoothing_ms);
  return text;
}

std::string ensemble(const FoldSettings& settings) {
  if (settings.ensemble_dirs.empty()) {
    return "";
  }
  return ", each network the mean of " + std::to_string(settings.ensemble_dirs.size() + 1) + " models";
}

std::string json_number(double v) { return std::isfinite(v) ? std::to_string(v) : "null"; }

bool role_trained(const std::vector<FoldResult>& folds, Role role) {
  return std::any_of(folds.begin(), folds.end(), [role](const FoldResult& f) { return f.kept_epoch[role] > 0; });
}

// The median over the folds of the epoch each model kept: with early stopping,
// the epoch count a model trained on every subject without a validation set
// (patience: 0) would take.
double median_kept_epoch(const std::vector<FoldResult>& folds, Role role) {
  std::vector<double> epochs;
  for (const FoldResult& f : folds) {
    epochs.push_back(static_cast<double>(f.kept_epoch[role]));
  }
  std::sort(epochs.begin(), epochs.end());
  const std::size_t n = epochs.size();
  return n % 2 == 1 ? epochs[n / 2] : 0.5 * (epochs[n / 2 - 1] + epochs[n / 2]);
}

void print_kept_epochs(const std::vector<FoldResult>& folds, const FoldSettings& settings) {
  std::printf("\nEpoch kept (%s):\n", settings.validation_subjects > 0
                                          ? "early stopping's best on the validation subjects"
                                          : "the last of a fixed number, no validation");
  for (std::size_t r = 0; r < kRoles; ++r) {
    const auto role = static_cast<Role>(r);
    if (!role_trained(folds, role)) {
      continue;
    }
    std::printf("%-33s", kRoleNames[r]);
    for (const FoldResult& f : folds) {
      std::printf(" %8zu", f.kept_epoch[r]);
    }
    std::printf(" median %.1f\n", median_kept_epoch(folds, role));
  }
}

}  // namespace

void print_report(const std::vector<FoldResult>& folds, const FoldSettings& settings) {
  bool transitions_started = false;
  std::printf(
      "\nLeave-one-subject-out, test recordings %s, mode probabilities %s, slope %s%s, steady gait (more than %zu "
      "samples from a labelled mode change):\n%-33s",
      settings.test_conditions.describe().c_str(), smoothing(settings.mode_smoothing_ms).c_str(),
      smoothing(settings.slope_smoothing_ms).c_str(), ensemble(settings).c_str(), settings.margin_samples,
      "left-out subject");
  for (const FoldResult& f : folds) {
    std::printf(" %8s", f.subject.c_str());
  }
  std::printf(" %8s %8s %8s\n", "pooled", "mean", "sd");
  for (const Row& row : rows(folds)) {
    if (row.transitions && !transitions_started) {
      std::printf("Transitions (the samples left out above):\n");
      transitions_started = true;
    }
    std::printf("%-33s", row.label);
    for (const FoldResult& f : folds) {
      std::printf(" %8s", cell(row.value(fold_scores(f, row)), row).c_str());
    }
    const Spread s = spread(folds, row);
    std::printf(" %8s %8s %8s\n", cell(row.value(pooled_scores(folds, row)), row).c_str(),
                is_count(row) ? "" : cell(s.mean, row).c_str(), is_count(row) ? "" : cell(s.sd, row).c_str());
  }
  print_confusion("classifier, steady", pooled_scores(folds, kClassifier, false));
  print_confusion("no history, steady", pooled_scores(folds, kBaseline, false));
  if (has_fused_scores(folds)) {
    std::printf(
        "\nMode with the slope: the classifier's probabilities times the likelihood of the estimator's slope in "
        "each mode,\nmeasured on the other subjects' steady gait (Bayes' rule).");
    print_confusion("mode with the slope, steady", pooled_fused_scores(folds, false));
  }
  print_kept_epochs(folds, settings);
}

void write_json(const std::vector<FoldResult>& folds, const FoldSettings& settings, const std::filesystem::path& path) {
  core::io::write_file_atomically(path, [&](std::ostream& out) {
    const auto scores_by_role = [&](const std::function<Scores(Role, bool)>& scores) {
      for (const bool transitions : {false, true}) {
        out << (transitions ? ", \"transitions\": {" : "\"steady\": {");
        for (std::size_t r = 0; r < kRoles; ++r) {
          out << (r ? ", " : "") << "\"" << kRoleNames[r] << "\": ";
          offline::eval::write_scores_json(out, scores(static_cast<Role>(r), transitions));
        }
        out << "}";
      }
    };
    // The fused modes' scores, after a role's: `, "classifier_with_slope": {"steady": …, "transitions": …}`.
    const auto fused_scores = [&](const std::function<Scores(bool)>& scores) {
      out << ", \"" << kFusedName << "\": {\"steady\": ";
      offline::eval::write_scores_json(out, scores(false));
      out << ", \"transitions\": ";
      offline::eval::write_scores_json(out, scores(true));
      out << "}";
    };
    out << "{\"protocol\": \"leave-one-subject-out\", \"test_conditions\": \"" << settings.test_conditions.describe()
        << "\", \"mode_smoothing_ms\": " << settings.mode_smoothing_ms
        << ", \"slope_smoothing_ms\": " << settings.slope_smoothing_ms
        << ", \"ensemble_members\": " << settings.ensemble_dirs.size() + 1
        << ", \"margin_samples\": " << settings.margin_samples
        << ", \"validation_subjects_per_fold\": " << settings.validation_subjects << ", \"folds\": [";
    for (std::size_t i = 0; i < folds.size(); ++i) {
      const FoldResult& f = folds[i];
      out << (i ? ", " : "") << "{\"subject\": \"" << f.subject << "\", \"validation_subjects\": {";
      for (std::size_t r = 0; r < kRoles; ++r) {
        out << (r ? ", " : "") << "\"" << kRoleNames[r] << "\": [";
        for (std::size_t k = 0; k < f.validation_subjects[r].size(); ++k) {
          out << (k ? ", " : "") << "\"" << f.validation_subjects[r][k] << "\"";
        }
        out << "]";
      }
      out << "}, \"kept_epoch\": {";
      for (std::size_t r = 0; r < kRoles; ++r) {
        out << (r ? ", " : "") << "\"" << kRoleNames[r] << "\": " << f.kept_epoch[r];
      }
      out << "}, ";
      scores_by_role([&](Role r, bool transitions) {
        return (transitions ? f.scores[r].transitions : f.scores[r].steady).scores();
      });
      if (f.fused_mode_scores) {
        fused_scores([&](bool transitions) {
          return (transitions ? f.fused_mode_scores->transitions : f.fused_mode_scores->steady).scores();
        });
      }
      out << "}";
    }
    out << "], \"median_kept_epoch\": {";
    for (std::size_t r = 0; r < kRoles; ++r) {
      const auto role = static_cast<Role>(r);
      out << (r ? ", " : "") << "\"" << kRoleNames[r]
          << "\": " << (role_trained(folds, role) ? json_number(median_kept_epoch(folds, role)) : "null");
    }
    out << "}, \"pooled\": {";
    scores_by_role([&](Role r, bool transitions) { return pooled_scores(folds, r, transitions); });
    if (has_fused_scores(folds)) {
      fused_scores([&](bool transitions) { return pooled_fused_scores(folds, transitions); });
    }
    out << "}, \"over_folds\": [";
    bool first = true;
    for (const Row& row : rows(folds)) {
      if (is_count(row)) {
        continue;
      }
      const Spread s = spread(folds, row);
      const std::string label = std::string(row.label).substr(std::string(row.label).find_first_not_of(' '));
      out << (first ? "" : ", ") << "{\"row\": \"" << label << "\", \"model\": \""
          << (row.fused ? kFusedName : kRoleNames[row.role]) << "\", \"part\": \""
          << (row.transitions ? "transitions" : "steady") << "\", \"mean\": " << json_number(s.mean * row.scale)
          << ", \"sd\": " << json_number(s.sd * row.scale) << "}";
      first = false;
    }
    out << "]}\n";
  });
}

}  // namespace gaitdds::tools::crossval
