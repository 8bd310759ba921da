// gait-eval: scores trained models on labelled recordings with the paper's
// protocol (docs/evaluation.md).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/core/eval/evaluate.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/training/dataset.hpp"
#include "gaitdds/core/util/memory.hpp"

namespace {

using namespace gaitdds::core;

struct NamedModel {
  const char* role;
  std::optional<model::Model> model;
};

struct RowScores {
  std::string name;
  eval::ScoreAccumulator estimator, classifier, baseline;
};

std::string percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", 100.0 * fraction);
  return std::isnan(fraction) ? "-" : text;
}

std::string number(double value) {
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", value);
  return std::isnan(value) ? "-" : text;
}

void print_row(const std::string& name, const eval::Scores& e, const eval::Scores& c, const eval::Scores& b) {
  std::printf("%-40s %12s %12s %14s %18s %10zu\n", name.c_str(), number(e.phase_mae_percent).c_str(),
              number(e.slope_mae_deg).c_str(), percent(c.accuracy).c_str(), percent(b.accuracy).c_str(),
              std::max({e.phase_samples, c.mode_samples, b.mode_samples}));
}

void write_scores_json(std::ofstream& out, const char* key, const eval::Scores& s) {
  const auto value = [](double v) { return std::isnan(v) ? std::string("null") : std::to_string(v); };
  out << "\"" << key << "\": {\"phase_samples\": " << s.phase_samples
      << ", \"phase_mae_percent\": " << value(s.phase_mae_percent)
      << ", \"phase_rmse_percent\": " << value(s.phase_rmse_percent) << ", \"slope_samples\": " << s.slope_samples
      << ", \"slope_mae_deg\": " << value(s.slope_mae_deg) << ", \"slope_rmse_deg\": " << value(s.slope_rmse_deg)
      << ", \"mode_samples\": " << s.mode_samples << ", \"accuracy\": " << value(s.accuracy) << ", \"confusion\": [";
  for (std::size_t t = 0; t < 3; ++t) {
    out << (t ? ", " : "") << "[" << s.confusion[t][0] << ", " << s.confusion[t][1] << ", " << s.confusion[t][2] << "]";
  }
  out << "]}";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-eval: gait phase MAE (circular), slope MAE and mode accuracy of trained models on labelled\n"
      "recordings, each normalised by its own level walking. Samples within --margin-samples of a labelled\n"
      "mode change are scored separately (the paper excludes 258 samples = 1.29 s)."};
  std::string estimator_path, classifier_path, baseline_path, json_path;
  std::size_t margin = eval::kPaperTransitionMarginSamples;
  double min_level_walking_s = 5.0;
  std::vector<std::string> recordings;
  app.add_option("--estimator", estimator_path, "gait phase / slope model file");
  app.add_option("--classifier", classifier_path, "mode classifier model file (300 ms window)");
  app.add_option("--baseline", baseline_path, "mode classifier without time history");
  app.add_option("--margin-samples", margin, "samples excluded before and after each mode change");
  app.add_option("--min-level-walking-s", min_level_walking_s, "level walking needed for normalisation");
  app.add_option("--json", json_path, "also write the scores as JSON");
  app.add_option("recordings", recordings, "labelled recordings (CSV)")->required();
  CLI11_PARSE(app, argc, argv);
  gaitdds::core::util::keep_freed_memory_for_reuse();

  std::vector<NamedModel> models{{"estimator", {}}, {"classifier", {}}, {"baseline", {}}};
  try {
    const std::string* paths[] = {&estimator_path, &classifier_path, &baseline_path};
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (!paths[i]->empty()) {
        models[i].model = model::load_model(*paths[i]);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-eval: %s\n", e.what());
    return 2;
  }
  if (!models[0].model && !models[1].model && !models[2].model) {
    std::fprintf(stderr, "gait-eval: give at least one of --estimator, --classifier, --baseline\n");
    return 2;
  }

  std::vector<RowScores> steady_rows;
  RowScores all{"all (steady)", {}, {}, {}};
  RowScores transitions{"transitions (excluded above)", {}, {}, {}};
  try {
    for (const auto& path : recordings) {
      const io::Recording recording = io::read_recording(path);
      RowScores row{path, {}, {}, {}};
      eval::ScoreAccumulator* steady_targets[] = {&row.estimator, &row.classifier, &row.baseline};
      eval::ScoreAccumulator* transition_targets[] = {&transitions.estimator, &transitions.classifier,
                                                      &transitions.baseline};
      for (std::size_t i = 0; i < models.size(); ++i) {
        if (!models[i].model) {
          continue;
        }
        const model::Model& m = *models[i].model;
        const auto min_samples = static_cast<std::size_t>(min_level_walking_s * m.features.sample_rate_hz);
        NormalizationStats stats;
        try {
          stats = training::level_walking_normalization(recording, m.features, margin, min_samples);
        } catch (const NormalizationError& e) {
          throw std::runtime_error(path + ": " + e.what());
        }
        const eval::ModelScores scores = eval::evaluate_model(m, recording, stats, margin);
        steady_targets[i]->merge(scores.steady);
        transition_targets[i]->merge(scores.transitions);
      }
      all.estimator.merge(row.estimator);
      all.classifier.merge(row.classifier);
      all.baseline.merge(row.baseline);
      steady_rows.push_back(std::move(row));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-eval: %s\n", e.what());
    return 1;
  }

  std::printf("steady gait: samples more than %zu from a labelled mode change\n", margin);
  std::printf("%-40s %12s %12s %14s %18s %10s\n", "recording", "phase MAE %", "slope MAE °", "acc 300 ms %",
              "acc no history %", "samples");
  for (auto& row : steady_rows) {
    print_row(row.name, row.estimator.scores(), row.classifier.scores(), row.baseline.scores());
  }
  print_row(all.name, all.estimator.scores(), all.classifier.scores(), all.baseline.scores());
  print_row(transitions.name, transitions.estimator.scores(), transitions.classifier.scores(),
            transitions.baseline.scores());
  if (models[1].model) {
    const auto& c = all.classifier.scores().confusion;
    std::printf("\nconfusion, classifier, steady (rows truth, columns predicted):\n%8s %8s %8s %8s\n", "", "LW", "SA",
                "SD");
    const char* names[] = {"LW", "SA", "SD"};
    for (std::size_t t = 0; t < 3; ++t) {
      std::printf("%8s %8zu %8zu %8zu\n", names[t], c[t][0], c[t][1], c[t][2]);
    }
  }

  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << "{\"margin_samples\": " << margin << ", \"recordings\": [";
    const auto write_row = [&](const RowScores& row, bool first) {
      out << (first ? "" : ", ") << "{\"name\": \"" << row.name << "\", ";
      write_scores_json(out, "estimator", row.estimator.scores());
      out << ", ";
      write_scores_json(out, "classifier", row.classifier.scores());
      out << ", ";
      write_scores_json(out, "baseline", row.baseline.scores());
      out << "}";
    };
    for (std::size_t i = 0; i < steady_rows.size(); ++i) {
      write_row(steady_rows[i], i == 0);
    }
    out << "], \"all_steady\": ";
    write_row(all, true);
    out << ", \"transitions\": ";
    write_row(transitions, true);
    out << "}\n";
    if (!out) {
      std::fprintf(stderr, "gait-eval: %s: cannot write\n", json_path.c_str());
      return 1;
    }
  }
  return 0;
}
