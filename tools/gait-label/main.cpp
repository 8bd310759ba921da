// gait-label: gait phase (and slope) labels from foot force sensors, as in the
// paper (docs/labelling.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/labels/force_labels.hpp"
#include "gaitdds/tools/command_line.hpp"

int main(int argc, char** argv) {
  using namespace gaitdds::core;
  using namespace gaitdds::offline;
  CLI::App app{
      "gait-label: touchdown/liftoff from F_sum = heel + ball + toe crossing a threshold, gait phase\n"
      "0 % → 63 % (liftoff) → 100 %, the paper's stride cleaning, and optionally slope labels from the\n"
      "mode labels. Writes a copy of the recording with new phase_percent (and slope_deg) columns."};
  std::string in_path, out_path;
  std::optional<double> threshold;
  std::optional<double> stair_slope_deg;
  labels::ForceLabelOptions options;
  bool mode_from_button = false;
  app.add_option("recording", in_path, "recording with heel_force, ball_force, toe_force columns")->required();
  app.add_option("--out", out_path, "labelled recording to write")->required();
  app.add_option("--threshold", threshold, "F_sum threshold (default: automatic, from the swing noise)");
  app.add_option("--stair-slope-deg", stair_slope_deg, "slope labels: 0 LW, +slope SA, -slope SD");
  app.add_flag("--mode-from-button", mode_from_button, "mode labels from the button column (each press holds)");
  app.add_option("--min-stride-s", options.min_stride_s, "shorter strides are removed")->capture_default_str();
  app.add_option("--max-stride-s", options.max_stride_s, "longer strides are removed")->capture_default_str();
  app.add_option("--min-phase-s", options.min_phase_duration_s, "shorter contacts/swings are chatter")
      ->capture_default_str();
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  options.threshold = threshold;

  try {
    formats::Recording recording = formats::read_recording(in_path);
    const labels::PhaseLabelling result = labels::label_gait_phase(recording, options);
    recording.phase_percent = result.phase_percent;
    if (mode_from_button) {
      if (recording.button.empty()) {
        throw std::invalid_argument(in_path + ": --mode-from-button: the recording has no button column");
      }
      recording.mode = labels::mode_labels_from_button(recording.button);
    }
    if (stair_slope_deg) {
      recording.slope_deg = labels::slope_labels_from_modes(recording.mode, *stair_slope_deg);
    }
    formats::write_recording(recording, out_path);
    std::printf("gait-label: %s: threshold %.2f%s, %zu touchdowns, %zu liftoffs\n", in_path.c_str(),
                result.events.threshold, threshold ? " (given)" : " (automatic)", result.events.touchdowns.size(),
                result.events.liftoffs.size());
    std::printf(
        "strides kept %zu; removed: %zu shorter than %.2f s, %zu longer than %.2f s, %zu without rotation, "
        "%zu without acceleration\n",
        result.strides_kept, result.removed_too_short, options.min_stride_s, result.removed_too_long,
        options.max_stride_s, result.removed_no_rotation, result.removed_no_acceleration);
    std::printf("wrote %s\n", out_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-label: %s\n", e.what());
    return 2;
  }
  return 0;
}
