// gait-sim: writes a simulated labelled recording (docs/simulator.md).
#include <CLI/CLI.hpp>
#include <array>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;

// The number after `marker` in item, up to the next marker; nullopt if absent.
std::optional<double> field_after(const std::string& item, char marker) {
  const auto at = item.find(marker);
  if (at == std::string::npos) {
    return std::nullopt;
  }
  const auto end = item.find_first_of(":@/~", at + 1);
  const std::string text = item.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
  std::size_t used = 0;
  const double value = std::stod(text, &used);
  if (used != text.size()) {
    throw std::invalid_argument(text);
  }
  return value;
}

// "LW:20,SA:15@35/1.3,LW:3~180,NW:3" → segments; throws std::invalid_argument quoting the bad item.
std::vector<sim::Segment> parse_sequence(const std::string& text, double default_slope_deg) {
  std::vector<sim::Segment> segments;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto colon = item.find(':');
    const auto mode = colon == std::string::npos ? std::nullopt : formats::parse_mode_label(item.substr(0, colon));
    if (!mode || *mode == formats::ModeLabel::Unlabelled) {
      throw std::invalid_argument("--sequence: '" + item +
                                  "' must look like LW:20, SA:15@35, LW:20/0.9, LW:3~180 or NW:3 (LW, SA, SD, NW)");
    }
    try {
      segments.push_back({*mode, field_after(item, ':').value(), field_after(item, '@').value_or(default_slope_deg),
                          field_after(item, '/').value_or(0.0), field_after(item, '~').value_or(0.0)});
    } catch (const std::logic_error&) {
      throw std::invalid_argument("--sequence: '" + item + "': duration, slope, stride and turn must be numbers");
    }
  }
  return segments;
}

// "1,-2.5,0" → {1, -2.5, 0}; throws std::invalid_argument naming the option.
std::array<double, 3> parse_triple(const std::string& option, const std::string& text) {
  std::array<double, 3> values{};
  std::stringstream items(text);
  std::string item;
  for (double& value : values) {
    try {
      if (!std::getline(items, item, ',')) {
        throw std::invalid_argument(item);
      }
      std::size_t used = 0;
      value = std::stod(item, &used);
      if (used != item.size()) {
        throw std::invalid_argument(item);
      }
    } catch (const std::logic_error&) {
      throw std::invalid_argument(option + ": needs three comma-separated numbers (x,y,z), got '" + text + "'");
    }
  }
  if (std::getline(items, item, ',')) {
    throw std::invalid_argument(option + ": needs three comma-separated numbers (x,y,z), got '" + text + "'");
  }
  return values;
}

// The same walk on both shanks: the left leg lags half a stride, and each
// leg's stance is longer or shorter by half the asymmetry. One hand-held
// button, so both files carry the right leg's presses.
std::vector<std::pair<std::string, formats::Recording>> simulate_legs(const sim::Scenario& scenario,
                                                                      const std::string& out_path, bool both_legs,
                                                                      double stance_asymmetry) {
  if (!both_legs) {
    return {{out_path, sim::GaitSimulator(scenario).simulate()}};
  }
  const std::filesystem::path out(out_path);
  const auto leg_path = [&](const std::string& side) {
    return (out.parent_path() / (out.stem().string() + "-" + side + out.extension().string())).string();
  };
  sim::Scenario right = scenario;
  right.side = "right";
  right.subject.stance_fraction -= 0.5 * stance_asymmetry;
  sim::Scenario left = scenario;
  left.side = "left";
  left.subject.stance_fraction += 0.5 * stance_asymmetry;
  left.lead_in_s = 0.5 * scenario.subject.stride_s;
  left.seed = scenario.seed + 1;  // independent sensor noise
  left.button.enabled = false;
  formats::Recording right_recording = sim::GaitSimulator(right).simulate();
  formats::Recording left_recording = sim::GaitSimulator(left).simulate();
  left_recording.button.assign(left_recording.size(), formats::ModeLabel::Unlabelled);
  for (std::size_t i = 0; i < std::min(right_recording.button.size(), left_recording.size()); ++i) {
    left_recording.button[i] = right_recording.button[i];
  }
  return {{leg_path("right"), std::move(right_recording)}, {leg_path("left"), std::move(left_recording)}};
}

// The command line; the texts are parsed into `scenario` by to_scenario().
struct Request {
  std::string out_path;
  std::string sequence = "NW:3,LW:20,SA:15,LW:10,SD:15,LW:10,NW:3";
  std::string misalignment = "0,0,0";
  std::string acc_bias = "0,0,0";
  std::string gyro_bias = "0,0,0";
  double slope_deg = 30.0;
  double acc_range_g = 16.0;
  double gyro_range_dps = 2000.0;
  double stance_asymmetry = 0.0;
  sim::Scenario scenario;
};

void add_options(CLI::App& app, Request& r) {
  sim::SubjectParameters& subject = r.scenario.subject;
  sim::SensorParameters& sensor = r.scenario.sensor;
  app.add_option("--out", r.out_path, "recording to write (CSV; its .yaml metadata goes beside it)")->required();
  app.add_option("--sequence", r.sequence, "segments MODE:seconds[@slope_deg], MODE one of LW SA SD NW")
      ->capture_default_str();
  app.add_option("--slope-deg", r.slope_deg, "stair slope of SA/SD segments without their own")->capture_default_str();
  app.add_option("--stride-s", subject.stride_s, "stride duration (0.6-2.0 s)")->capture_default_str();
  app.add_option("--stance-fraction", subject.stance_fraction, "liftoff as a fraction of the stride")
      ->capture_default_str();
  app.add_option("--stride-length-m", subject.level_stride_length_m, "level-walking stride length")
      ->capture_default_str();
  app.add_option("--stair-going-m", subject.stair_going_m, "depth of one stair step")->capture_default_str();
  app.add_option("--angle-scale", subject.angle_scale, "scales the shank-angle excursions")->capture_default_str();
  app.add_option("--sensor-height-m", sensor.height_above_ankle_m, "sensor height above the ankle")
      ->capture_default_str();
  app.add_option("--misalignment-deg", r.misalignment, "sensor rotation about shank x,y,z")->capture_default_str();
  app.add_option("--acc-bias-mps2", r.acc_bias, "constant accelerometer bias on sensor x,y,z")->capture_default_str();
  app.add_option("--gyro-bias-radps", r.gyro_bias, "constant gyroscope bias on sensor x,y,z")->capture_default_str();
  app.add_option("--shank-length-m", subject.shank_length_m, "knee to ankle")->capture_default_str();
  app.add_option("--acc-noise-mps2", sensor.acc_noise_mps2, "accelerometer noise (std)")->capture_default_str();
  app.add_option("--gyro-noise-radps", sensor.gyro_noise_radps, "gyroscope noise (std)")->capture_default_str();
  app.add_option("--acc-range-g", r.acc_range_g, "accelerometer full scale")->capture_default_str();
  app.add_option("--gyro-range-dps", r.gyro_range_dps, "gyroscope full scale")->capture_default_str();
  app.add_option("--seed", r.scenario.seed, "noise seed")->capture_default_str();
  app.add_option("--sample-rate-hz", r.scenario.sample_rate_hz, "IMU sample rate")
      ->check(CLI::Range(20.0, 2000.0))
      ->capture_default_str();
  app.add_option("--subject", r.scenario.subject_id, "subject id written to the metadata")->capture_default_str();
  app.add_option("--side", r.scenario.side, "left, right, or both (writes <out>-right.csv and <out>-left.csv)")
      ->capture_default_str();
  app.add_option("--stance-asymmetry", r.stance_asymmetry,
                 "with --side both: left minus right stance fraction (e.g. 0.04 for a prosthesis user)")
      ->capture_default_str();
}

// Throws std::invalid_argument naming the option.
void complete_scenario(Request& r) {
  sim::Scenario& scenario = r.scenario;
  scenario.segments = parse_sequence(r.sequence, r.slope_deg);
  scenario.sensor.misalignment_deg = parse_triple("--misalignment-deg", r.misalignment);
  scenario.sensor.acc_bias_mps2 = parse_triple("--acc-bias-mps2", r.acc_bias);
  scenario.sensor.gyro_bias_radps = parse_triple("--gyro-bias-radps", r.gyro_bias);
  scenario.sensor.acc_range_mps2 = r.acc_range_g * sim::kGravityMps2;
  scenario.sensor.gyro_range_radps = r.gyro_range_dps * std::numbers::pi / 180.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-sim: simulates a shank IMU (and foot force sensors) with exact gait phase, slope and mode\n"
      "labels from a kinematic model of the shank, and writes it in the labelled recording format."};
  Request request;
  add_options(app, request);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  try {
    complete_scenario(request);
    sim::Scenario& scenario = request.scenario;
    const bool both_legs = scenario.side == "both";
    if (!both_legs && request.stance_asymmetry != 0.0) {
      throw std::invalid_argument("--stance-asymmetry: needs --side both");
    }
    if (both_legs) {
      scenario.side = "right";  // validated per leg below
    }
    for (const auto& [path, recording] :
         simulate_legs(scenario, request.out_path, both_legs, request.stance_asymmetry)) {
      formats::write_recording(recording, path);
      std::printf("gait-sim: wrote %s: %zu samples (%.1f s) at %.0f Hz, %zu segments\n", path.c_str(), recording.size(),
                  static_cast<double>(recording.size()) / scenario.sample_rate_hz, scenario.sample_rate_hz,
                  scenario.segments.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-sim: %s\n", e.what());
    return 2;
  }
  return 0;
}
