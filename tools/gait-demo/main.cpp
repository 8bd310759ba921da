// gait-demo: the method without DDS. Simulates a walk with stairs and stops,
// runs the paper's method on it sample by sample with the default models and
// the paper's per-recording normalisation, and prints estimates against the
// simulator's truth. The README's main job runs the same walk through the
// services instead (deploy/run-demo.sh).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/signal/gait_phase.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
using Clock = std::chrono::steady_clock;

const char* mode_name(std::size_t index) { return index == 0 ? "LW" : (index == 1 ? "SA" : "SD"); }

std::string label_text(double value, const char* format) {
  if (std::isnan(value)) {
    return "-";
  }
  char text[16];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

struct Models {
  model::Model estimator;
  model::Model classifier;
};

Models load_models(const std::string& models_dir) {
  Models m{model::load_model(models_dir + "/estimator.model"), model::load_model(models_dir + "/classifier.model")};
  model::check_feature_compatibility(m.classifier, m.estimator.features, models_dir + "/classifier.model");
  return m;
}

// A subject none of the models was trained on (see models/README.md), with one corrupted sample.
formats::Recording demo_walk(std::uint64_t seed, std::size_t& nan_index) {
  formats::Recording recording = sim::GaitSimulator(sim::named_scenario("demo", seed)).simulate();
  nan_index = recording.size() / 2;
  recording.gyro_radps[nan_index][2] = std::numeric_limits<double>::quiet_NaN();
  return recording;
}

// The method sample by sample, as a service runs it, with the steady-gait
// scores and the compute time per sample.
class DemoRun {
 public:
  DemoRun(const Models& models, const signal::NormalizationStats& stats, const formats::Recording& recording)
      : preprocessor_(models.estimator.features, stats),
        estimate_(models.estimator),
        classify_(models.classifier),
        window_(preprocessor_.window().flattened_size()),
        recording_(recording),
        near_change_(training::near_mode_change(recording.mode, eval::kPaperTransitionMarginSamples)) {}

  void step(std::size_t i, bool print) {
    const auto start = Clock::now();
    const signal::PreprocessStatus status =
        preprocessor_.step(signal::SagittalSample::from_shank_frame(recording_.acc_mps2[i], recording_.gyro_radps[i]));
    std::span<const float> phase_slope, probabilities;
    if (status == signal::PreprocessStatus::WindowReady) {
      preprocessor_.window().copy_flattened(window_);
      phase_slope = estimate_.predict(window_);
      probabilities = classify_.predict(window_);
      compute_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    }
    const bool ready = !phase_slope.empty();
    const double phase = ready ? signal::vector_to_phase({phase_slope[0], phase_slope[1]}) : std::nan("");
    const std::size_t mode =
        ready ? static_cast<std::size_t>(std::max_element(probabilities.begin(), probabilities.end()) -
                                         probabilities.begin())
              : 0;
    const bool walking = formats::is_gait_mode(recording_.mode[i]);
    if (ready && walking && !near_change_[i]) {
      steady_.add_phase(recording_.phase_percent[i], phase);
      steady_.add_slope(recording_.slope_deg[i], phase_slope[2]);
      steady_.add_mode(static_cast<std::size_t>(recording_.mode[i]), mode);
    }
    if (!print && status != signal::PreprocessStatus::InvalidInput) {
      return;
    }
    const char* status_text = status == signal::PreprocessStatus::InvalidInput
                                  ? "invalid input: rejected, window restarts"
                              : !ready  ? "window filling"
                              : walking ? "valid"
                                        : "standing: meaningless here; the services report NOT_WALKING";
    std::printf("%7.2f | %-5s %7s %7s | %-5s %6s %7s %7s | %s\n", recording_.time_s[i],
                formats::to_string(recording_.mode[i]), label_text(recording_.phase_percent[i], "%.1f").c_str(),
                label_text(recording_.slope_deg[i], "%+.1f").c_str(), ready ? mode_name(mode) : "-",
                ready ? label_text(probabilities[mode], "%.3f").c_str() : "-", label_text(phase, "%.1f").c_str(),
                ready ? label_text(phase_slope[2], "%+.1f").c_str() : "-", status_text);
  }

  void print_summary() {
    const eval::Scores s = steady_.scores();
    std::sort(compute_us_.begin(), compute_us_.end());
    std::printf("\nsteady gait (more than 1.29 s from a mode change), %zu samples:\n", s.phase_samples);
    std::printf("  gait phase MAE %.2f %%   slope MAE %.2f°   mode accuracy %.2f %%\n", s.phase_mae_percent,
                s.slope_mae_deg, 100.0 * s.accuracy);
    std::printf("  compute per sample (features + both networks): median %.2f µs, max %.2f µs, budget 5000 µs\n",
                compute_us_[compute_us_.size() / 2], compute_us_.back());
    std::printf("  rejected input samples: %llu\n", static_cast<unsigned long long>(preprocessor_.invalid_samples()));
  }

 private:
  signal::Preprocessor preprocessor_;
  model::SingleSamplePredictor estimate_;
  model::SingleSamplePredictor classify_;
  std::vector<float> window_;
  const formats::Recording& recording_;
  std::vector<bool> near_change_;
  eval::ScoreAccumulator steady_;
  std::vector<double> compute_us_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-demo: a simulated walk (level, stairs up and down, standing) through the paper's method with\n"
      "gaitdds' default models, sample by sample every 5 ms, printed against the simulator's truth."};
  std::string models_dir = GAITDDS_DEFAULT_MODEL_DIR;
  std::uint64_t seed = 21;
  double print_every_s = 0.5;
  app.add_option("--models-dir", models_dir, "folder with estimator.model and classifier.model")->capture_default_str();
  app.add_option("--seed", seed, "simulation seed")->capture_default_str();
  app.add_option("--print-every-s", print_every_s, "seconds between printed lines")->capture_default_str();
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  Models models;
  try {
    models = load_models(models_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-demo: %s\n", e.what());
    return 2;
  }
  std::size_t nan_index = 0;
  const formats::Recording recording = demo_walk(seed, nan_index);
  std::printf(
      "gaitdds demo: %.0f s simulated walk at %.0f Hz (%zu samples): standing, level walking, 30° stairs up,\n"
      "level, stairs down, level, standing; one corrupted (NaN) sample at t = %.3f s.\n",
      recording.time_s.back(), recording.metadata.sample_rate_hz, recording.size(), recording.time_s[nan_index]);
  std::printf("models: %s (%s), %s (%s)\n", models.estimator.model_id.c_str(),
              (models_dir + "/estimator.model").c_str(), models.classifier.model_id.c_str(),
              (models_dir + "/classifier.model").c_str());
  const signal::NormalizationStats stats = training::level_walking_normalization(
      recording, models.estimator.features, eval::kPaperTransitionMarginSamples, 400);
  std::printf("normalisation: this recording's own level walking (%zu samples), as the paper does\n\n",
              stats.samples_used);

  DemoRun run(models, stats, recording);
  const auto print_every = static_cast<std::size_t>(print_every_s * recording.metadata.sample_rate_hz);
  std::printf("%7s | %-5s %7s %7s | %-5s %6s %7s %7s | %s\n", "t s", "truth", "phase%", "slope°", "est.", "p", "phase%",
              "slope°", "status");
  for (std::size_t i = 0; i < recording.size(); ++i) {
    run.step(i, i % print_every == 0);
  }
  run.print_summary();
  return 0;
}
