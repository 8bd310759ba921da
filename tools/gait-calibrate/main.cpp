// gait-calibrate: the per-device feature normalisation (paper II.C.5) of a
// labelled recording, written as a calibration file the estimator and
// classifier load at start (docs/calibration.md).
#include <CLI/CLI.hpp>

#include <optional>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/offline/eval/evaluate.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/tools/command_line.hpp"

int main(int argc, char** argv) {
  using namespace gaitdds::core;
  using namespace gaitdds::offline;
  CLI::App app{
      "gait-calibrate: per-device feature normalisation from the steady level walking of a labelled recording,\n"
      "as the paper computes it, written to (or merged into) a calibration file for the services."};
  std::string recording_path, model_path, device_id, out_path;
  std::size_t margin = eval::kPaperTransitionMarginSamples;
  double min_level_walking_s = 2.0;
  app.add_option("recording", recording_path, "labelled recording (CSV + YAML)")->required();
  app.add_option("--model", model_path, "model whose feature configuration to use")->required();
  app.add_option("--device-id", device_id, "device the calibration is for (default: the recording's device_id)");
  app.add_option("-o,--out", out_path, "calibration file; an existing one keeps its other devices")->required();
  app.add_option("--margin-samples", margin, "samples left out either side of a mode change")->capture_default_str();
  app.add_option("--min-level-walking-s", min_level_walking_s, "least steady level walking to accept")
      ->capture_default_str();
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  try {
    const formats::Recording recording = formats::read_recording(recording_path);
    const model::Model model = model::load_model(model_path);
    if (device_id.empty()) {
      device_id = recording.metadata.device_id;
    }
    if (device_id.empty() || device_id.size() > 32) {
      throw std::invalid_argument("--device-id: must be 1..32 characters (the recording names no device)");
    }
    io::CalibrationSet set;
    set.features = model.features;
    if (std::filesystem::exists(out_path)) {
      set = io::load_calibration_file(out_path);
      io::check_calibration_matches(set, model.features, out_path);
    }
    const auto min_samples = static_cast<std::size_t>(min_level_walking_s * model.features.sample_rate_hz);
    io::DeviceCalibration calibration;
    calibration.stats = training::level_walking_normalization(recording, model.features, margin, min_samples);
    calibration.source = "offline";
    set.devices[device_id] = calibration;
    io::save_calibration_file(set, out_path);
    std::printf("%s: %s normalised from %zu samples of steady level walking in %s\n", out_path.c_str(),
                device_id.c_str(), calibration.stats.samples_used, recording_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-calibrate: %s\n", e.what());
    return 2;
  }
  return 0;
}
