// gait-personalize: a calibration walk recorded by the services (the
// recorder's MCAP, with the mode button's presses) → the estimator and the
// classifier fine-tuned to that person, each kept only where it beats the
// generic network on a held-out part of the walk (docs/personalization.md).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/offline/labels/force_labels.hpp"
#include "gaitdds/offline/personalize/personalization.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "gaitdds/tools/recorded_session.hpp"

namespace {

using namespace gaitdds;
namespace fs = std::filesystem;
namespace personalize = offline::personalize;
namespace model = core::model;

struct Request {
  std::vector<std::string> recordings;
  fs::path out_dir, base_models_dir;
  std::string device_id, side;
  double sample_rate_hz = 200.0;
  double stair_slope_deg = 30.0;
  offline::labels::ForceLabelOptions force_labels;
  personalize::PersonalizationSettings settings;
};

class Refusal : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LabelledWalk {
  offline::formats::Recording recording;
  std::size_t phase_labelled_strides = 0;
  std::string phase_source;
};

// The session's device as a recording labelled from what it holds: modes from
// the button's presses, slopes from the modes, phase from the foot force
// sensors when it has them.
LabelledWalk labelled_walk(const Request& r) {
  const tools::RecordedSession session = tools::read_recorded_session(r.recordings, [](const std::string& warning) {
    std::fprintf(stderr, "gait-personalize: %s\n", warning.c_str());
  });
  const std::string device = tools::choose_device(session, r.device_id);
  tools::SampleTimes times;
  LabelledWalk walk{tools::to_recording(session, device, r.sample_rate_hz, times), 0, ""};
  offline::formats::Recording& rec = walk.recording;
  std::string side = r.side.empty() ? tools::side_of_device_id(device) : r.side;
  if (side.empty()) {
    side = "unknown";
  }
  rec.metadata = {device, side, "personal", r.sample_rate_hz, "gait-personalize of " + r.recordings.front(), {}};
  if (rec.button.empty()) {
    throw Refusal("the recording has no mode-button presses (gait/mode_label): they are the walk's mode labels");
  }
  rec.mode = offline::labels::mode_labels_from_button(rec.button);
  rec.slope_deg = offline::labels::slope_labels_from_modes(rec.mode, r.stair_slope_deg);
  if (rec.has_contact()) {
    const offline::labels::PhaseLabelling phase = offline::labels::label_gait_phase(rec, r.force_labels);
    rec.phase_percent = phase.phase_percent;
    walk.phase_labelled_strides = phase.strides_kept;
    walk.phase_source = "foot force sensors: " + std::to_string(phase.strides_kept) + " strides";
  } else {
    walk.phase_source = "none (the recording has no gait/contact foot force sensors)";
  }
  return walk;
}

model::Model load_base_model(const fs::path& path, model::ModelKind kind) {
  model::Model m = model::load_model(path);
  if (m.kind != kind) {
    throw std::runtime_error(path.string() + ": kind: " + to_string(m.kind) + ", expected " + to_string(kind));
  }
  return m;
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f %%", 100.0 * fraction);
  return text;
}

std::string figures(model::ModelKind kind, const offline::eval::Scores& s) {
  char text[160];
  if (kind == model::ModelKind::Estimator) {
    std::snprintf(text, sizeof text, "phase MAE %.2f %%, slope MAE %.2f° (%zu samples)", s.phase_mae_percent,
                  s.slope_mae_deg, s.phase_samples);
  } else {
    std::snprintf(text, sizeof text, "accuracy %s, balanced %s (%zu samples)", percent(s.accuracy).c_str(),
                  percent(s.balanced_accuracy).c_str(), s.mode_samples);
  }
  return text;
}

int run(const Request& r) {
  if (fs::exists(r.out_dir) && fs::exists(r.base_models_dir) && fs::equivalent(r.out_dir, r.base_models_dir)) {
    throw std::runtime_error("--out: " + r.out_dir.string() + " is the --base-models folder; choose another");
  }
  const std::array<std::pair<const char*, model::ModelKind>, 2> networks = {
      std::pair{"estimator", model::ModelKind::Estimator}, std::pair{"classifier", model::ModelKind::Classifier}};
  std::size_t guard_samples = 0;
  for (const auto& [name, kind] : networks) {
    guard_samples = std::max(
        guard_samples,
        load_base_model(r.base_models_dir / (std::string(name) + ".model"), kind).features.window_length_samples);
  }
  const LabelledWalk walk = labelled_walk(r);
  if (const std::optional<std::string> refusal = personalize::walk_refusal(walk.recording, r.settings)) {
    throw Refusal(*refusal);
  }
  const personalize::WalkSplit split =
      personalize::split_walk(walk.recording, r.settings.held_out_fraction, guard_samples);
  std::ostringstream report;
  report << "calibration walk: " << r.recordings.front() << (r.recordings.size() > 1 ? " (and more)" : "")
         << ", device " << walk.recording.metadata.device_id << ", "
         << static_cast<double>(walk.recording.size()) / r.sample_rate_hz << " s\n"
         << "phase labels: " << walk.phase_source << "\n"
         << "held out: the last " << percent(r.settings.held_out_fraction) << " of every stretch of one mode\n";
  fs::create_directories(r.out_dir);
  std::size_t personalised = 0;
  for (const auto& [name, kind] : networks) {
    std::printf("gait-personalize: fine-tuning the %s\n", name);
    std::fflush(stdout);
    personalize::NetworkOutcome outcome =
        personalize::personalize_network(r.base_models_dir / (std::string(name) + ".model"), split,
                                         walk.phase_labelled_strides, r.settings, [](const std::string& line) {
                                           std::printf("%s\n", line.c_str());
                                           std::fflush(stdout);
                                         });
    if (outcome.personalised) {
      outcome.model.training.data = r.recordings;
      ++personalised;
    }
    const fs::path out_path = r.out_dir / (std::string(name) + ".model");
    model::save_model(outcome.model, out_path);
    report << name << ": " << (outcome.personalised ? "personal" : "generic") << " — " << outcome.reason << "\n"
           << "  generic on the held-out part:  " << figures(kind, outcome.generic_on_held_out) << "\n";
    if (outcome.best_epoch > 0) {
      report << "  personal on the held-out part: " << figures(kind, outcome.personal_on_held_out) << "\n";
    }
    report << "  wrote " << out_path.string() << "\n";
  }
  report << (personalised == 0 ? "neither network beat the generic one: the folder holds copies of the generic models\n"
                               : "")
         << "use them: model: " << (r.out_dir / "estimator.model").string()
         << " in estimator.yaml, model: " << (r.out_dir / "classifier.model").string()
         << " in classifier.yaml; then send both services SIGHUP (or restart them)\n";
  const fs::path report_path = r.out_dir / "personalize.txt";
  std::ofstream report_file(report_path);
  report_file << report.str();
  report_file.close();
  if (!report_file) {
    throw std::runtime_error(report_path.string() + ": cannot write the report (the models are written)");
  }
  std::printf("%s", report.str().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-personalize: fine-tunes the estimator and the classifier on one person's calibration walk, recorded by\n"
      "the services (MCAP with gait/imu and the mode button's gait/mode_label; foot force sensors on gait/contact\n"
      "give the phase labels). Each network is kept only if it beats the generic one on a held-out part of the\n"
      "walk. A walk too short or without stairs is refused (exit 2) with the reason."};
  Request r;
  app.add_option("recordings", r.recordings, "MCAP files of the calibration walk, in order")->required();
  app.add_option("--out", r.out_dir, "folder to write estimator.model, classifier.model, personalize.txt")->required();
  app.add_option("--base-models", r.base_models_dir, "folder of the generic estimator.model and classifier.model")
      ->required();
  app.add_option("--device-id", r.device_id, "device to personalise (needed when the recording has several)");
  app.add_option("--side", r.side, "left or right (default: from a device id starting with left/right)");
  app.add_option("--sample-rate-hz", r.sample_rate_hz, "the MCU's sample rate")->capture_default_str();
  app.add_option("--stair-slope-deg", r.stair_slope_deg, "slope of the stairs walked (labels: +ascent, -descent)")
      ->capture_default_str();
  app.add_option("--min-walk-s", r.settings.min_walk_s, "labelled walking and stairs needed")->capture_default_str();
  app.add_option("--min-mode-s", r.settings.min_mode_s, "of each of level walking, stair ascent, stair descent")
      ->capture_default_str();
  app.add_option("--held-out-fraction", r.settings.held_out_fraction, "of every stretch of one mode")
      ->check(CLI::Range(0.05, 0.5))
      ->capture_default_str();
  app.add_option("--min-strides", r.settings.min_strides, "phase-labelled strides needed to fine-tune the estimator")
      ->capture_default_str();
  app.add_option("--max-epochs", r.settings.max_epochs, "of each fine-tuning (early stopping ends it sooner)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--min-stride-s", r.force_labels.min_stride_s, "shorter strides get no phase label")
      ->capture_default_str();
  app.add_option("--max-stride-s", r.force_labels.max_stride_s, "longer strides get no phase label")
      ->capture_default_str();
  app.add_option("--threads", r.settings.threads, "threads of the matrix products")->check(CLI::Range(1, 64));
  if (const std::optional<int> exit_code = tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    return run(r);
  } catch (const Refusal& e) {
    std::fprintf(stderr, "gait-personalize: %s: refused: %s\n", r.recordings.front().c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-personalize: %s\n", e.what());
  }
  return 2;
}
