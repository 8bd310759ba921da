// gait-realism: holds the simulator against real shank data (docs/simulator.md#realism).
// Stride-normalised mean curves of the sagittal angular rate and accelerations
// per mode, from HuGaDB and from gait-sim, segmented the same way (mid-swing
// peak to mid-swing peak), compared by correlation and amplitude ratio.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gaitdds/core/io/atomic_file.hpp"
#include "gaitdds/offline/eval/stride_curves.hpp"
#include "gaitdds/offline/formats/hugadb.hpp"
#include "gaitdds/offline/plot/svg_figure.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds::core;
using namespace gaitdds::offline;
namespace hugadb = formats::hugadb;

constexpr std::array kModes{formats::ModeLabel::LevelWalking, formats::ModeLabel::StairAscent,
                            formats::ModeLabel::StairDescent};
constexpr std::array<const char*, 3> kChannelNames{"gyro_right_radps", "acc_proximal_mps2", "acc_anterior_mps2"};
constexpr std::array<const char*, 3> kChannelTitles{"sagittal angular rate (rad/s)", "long-axis acceleration (m/s²)",
                                                    "anterior acceleration (m/s²)"};
constexpr double kMinRunS = 3.0;     // shorter stretches of one activity hold no steady stride
constexpr double kSimSettleS = 4.0;  // simulated walks start standing: leave the first strides out
constexpr double kHugadbAccRangeMps2 = 2.0 * 9.81;

// The three sagittal channels of a stretch, in the order of kChannelNames.
struct Channels {
  std::array<std::vector<double>, 3> values;
  void append(const signal::Vec3& acc, const signal::Vec3& gyro) {
    values[0].push_back(gyro[2]);
    values[1].push_back(acc[1]);
    values[2].push_back(acc[0]);
  }
  [[nodiscard]] std::vector<std::span<const double>> spans() const { return {values[0], values[1], values[2]}; }
};

std::size_t mode_index(formats::ModeLabel mode) { return static_cast<std::size_t>(mode); }

struct RealData {
  std::vector<eval::StrideAverager> averagers{3, eval::StrideAverager(3)};
  std::size_t shanks_used = 0;
  std::vector<std::string> skipped;  // "file side: reason"
};

void add_hugadb_shank(const hugadb::File& file, const std::string& side, RealData& real) {
  const hugadb::ShankData shank = hugadb::shank_data(file, side);
  if (shank.gyro_clipped_fraction > hugadb::kMaxGyroClippedFraction) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "%.1f %% of gyroscope samples at full scale",
                  100.0 * shank.gyro_clipped_fraction);
    real.skipped.push_back(file.path.filename().string() + " " + side + ": " + reason);
    return;
  }
  ++real.shanks_used;
  std::size_t begin = 0;
  while (begin < shank.activity.size()) {
    std::size_t end = begin;
    while (end < shank.activity.size() && shank.activity[end] == shank.activity[begin]) {
      ++end;
    }
    const formats::ModeLabel mode = hugadb::mode_of(shank.activity[begin]);
    if (formats::is_gait_mode(mode) && static_cast<double>(end - begin) >= kMinRunS * hugadb::kSampleRateHz) {
      Channels run;
      for (std::size_t i = begin; i < end; ++i) {
        run.append(shank.acc_mps2[i], shank.gyro_radps[i]);
      }
      const auto peaks = eval::find_midswing_peaks(run.values[0], hugadb::kSampleRateHz);
      real.averagers[mode_index(mode)].add(run.spans(), peaks, hugadb::kSampleRateHz);
    }
    begin = end;
  }
}

RealData read_hugadb(const std::filesystem::path& root, const std::set<int>& subjects) {
  const std::vector<std::filesystem::path> files = hugadb::data_files(root, subjects);
  const hugadb::CorruptionList corrupt = hugadb::read_corruption_list(root / "corrupted_gyro.tsv");
  RealData real;
  for (const auto& path : files) {
    const hugadb::File file = hugadb::read_file(path);
    for (const std::string side : {"left", "right"}) {
      if (hugadb::is_listed_corrupt(corrupt, path, side + "_shank")) {
        real.skipped.push_back(path.filename().string() + " " + side + ": listed in corrupted_gyro.tsv");
      } else {
        add_hugadb_shank(file, side, real);
      }
    }
  }
  return real;
}

// The simulator's default subject walking one mode on 30° stairs, recorded
// the way HuGaDB was: mid-shin, 56.35 Hz, ±2 g accelerometer.
eval::StrideCurves simulate(formats::ModeLabel mode, double sensor_height_m) {
  sim::Scenario scenario;
  scenario.segments = {{formats::ModeLabel::NotWalking, 2.0, 30.0}, {mode, 90.0, 30.0}};
  scenario.sample_rate_hz = hugadb::kSampleRateHz;
  scenario.sensor.height_above_ankle_m = sensor_height_m;
  scenario.sensor.acc_range_mps2 = kHugadbAccRangeMps2;
  const formats::Recording recording = sim::GaitSimulator(scenario).simulate();
  Channels walk;
  for (std::size_t i = 0; i < recording.size(); ++i) {
    if (recording.time_s[i] >= kSimSettleS) {
      walk.append(recording.acc_mps2[i], recording.gyro_radps[i]);
    }
  }
  eval::StrideAverager averager(3);
  averager.add(walk.spans(), eval::find_midswing_peaks(walk.values[0], hugadb::kSampleRateHz), hugadb::kSampleRateHz);
  return averager.result();
}

plot::Figure comparison_figure(const std::vector<eval::StrideCurves>& real,
                               const std::vector<eval::StrideCurves>& sim) {
  plot::Figure figure;
  figure.title = "gait-sim vs HuGaDB: stride-normalised mean curves (mid-swing to mid-swing)";
  figure.columns = 3;
  for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
    for (const formats::ModeLabel mode : kModes) {
      const std::size_t m = mode_index(mode);
      plot::Panel panel;
      panel.title = std::string(formats::to_string(mode)) + ": " + kChannelTitles[c];
      panel.x_label = "% of stride from mid-swing";
      std::vector<double> x(real[m].mean.empty() ? 0 : real[m].mean[c].size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = 100.0 * static_cast<double>(i) / static_cast<double>(x.size() - 1);
      }
      if (!real[m].mean.empty()) {
        panel.series.push_back({"HuGaDB", x, real[m].mean[c], "#222222", false});
      }
      if (!sim[m].mean.empty()) {
        panel.series.push_back({"gait-sim", x, sim[m].mean[c], "#d62728", true});
      }
      figure.panels.push_back(std::move(panel));
    }
  }
  return figure;
}

std::set<int> parse_subjects(const std::string& text) {
  std::set<int> subjects;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      subjects.insert(std::stoi(item, &used));
      if (used != item.size()) {
        throw std::invalid_argument(item);
      }
    } catch (const std::logic_error&) {
      throw std::invalid_argument("--subjects: '" + item + "' is not a subject number");
    }
  }
  return subjects;
}

struct Request {
  std::string hugadb_dir;
  std::string subjects_text;
  std::string json_path;
  std::string plot_path;
  std::string csv_path;
  double sensor_height_m = 0.20;
  double required_correlation = 0.0;
};

// Real and simulated mean curves, indexed by mode_index().
struct Comparison {
  RealData data;
  std::vector<eval::StrideCurves> real;
  std::vector<eval::StrideCurves> simulated;

  [[nodiscard]] bool has_strides(std::size_t m) const { return real[m].strides > 0 && simulated[m].strides > 0; }
  [[nodiscard]] eval::CurveComparison channel(std::size_t m, std::size_t c) const {
    return eval::compare_curves(simulated[m].mean[c], real[m].mean[c]);
  }
};

Comparison compare(const Request& request) {
  Comparison comparison;
  comparison.data = read_hugadb(request.hugadb_dir, parse_subjects(request.subjects_text));
  for (const formats::ModeLabel mode : kModes) {
    comparison.real.push_back(comparison.data.averagers[mode_index(mode)].result());
    comparison.simulated.push_back(simulate(mode, request.sensor_height_m));
  }
  return comparison;
}

// Prints one row per mode and channel; false when a mode has no strides or the
// angular rate correlates less than required.
bool print_table(const Comparison& comparison, double required_correlation) {
  std::printf("HuGaDB: %zu shank recordings used, %zu skipped (corrupted gyroscope)\n", comparison.data.shanks_used,
              comparison.data.skipped.size());
  std::printf("%-4s %-18s %8s %8s %10s %10s %12s\n", "mode", "channel", "strides", "sim", "stride_s", "corr",
              "amp_ratio");
  bool meets = true;
  for (const formats::ModeLabel mode : kModes) {
    const std::size_t m = mode_index(mode);
    const eval::StrideCurves& real = comparison.real[m];
    const eval::StrideCurves& simulated = comparison.simulated[m];
    if (!comparison.has_strides(m)) {
      std::printf("%-4s no strides found (real %zu, simulated %zu)\n", formats::to_string(mode), real.strides,
                  simulated.strides);
      meets = false;
      continue;
    }
    for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
      const eval::CurveComparison cmp = comparison.channel(m, c);
      std::printf("%-4s %-18s %8zu %8zu %4.2f/%4.2f %10.3f %12.2f\n", formats::to_string(mode), kChannelNames[c],
                  real.strides, simulated.strides, real.mean_stride_s, simulated.mean_stride_s, cmp.correlation,
                  cmp.amplitude_ratio);
      if (c == 0 && cmp.correlation < required_correlation) {
        meets = false;
      }
    }
  }
  return meets;
}

void write_json(const Comparison& comparison, const std::filesystem::path& path) {
  io::write_file_atomically(path, [&](std::ostream& json) {
    json << "{\"shank_recordings_used\": " << comparison.data.shanks_used << ", \"modes\": {";
    const char* separator = "";
    for (const formats::ModeLabel mode : kModes) {
      const std::size_t m = mode_index(mode);
      if (!comparison.has_strides(m)) {
        continue;
      }
      json << separator << "\"" << formats::to_string(mode) << "\": {\"real_strides\": " << comparison.real[m].strides
           << ", \"real_stride_s\": " << comparison.real[m].mean_stride_s
           << ", \"sim_stride_s\": " << comparison.simulated[m].mean_stride_s << ", \"channels\": {";
      separator = ", ";
      for (std::size_t c = 0; c < kChannelNames.size(); ++c) {
        const eval::CurveComparison cmp = comparison.channel(m, c);
        json << (c == 0 ? "" : ", ") << "\"" << kChannelNames[c] << "\": {\"correlation\": " << cmp.correlation
             << ", \"amplitude_ratio\": " << cmp.amplitude_ratio << "}";
      }
      json << "}}";
    }
    json << "}}\n";
  });
}

void write_curves_csv(const Comparison& comparison, const std::filesystem::path& path) {
  io::write_file_atomically(path, [&](std::ostream& out) {
    out << "mode,channel,percent_from_midswing,hugadb,sim\n";
    for (const formats::ModeLabel mode : kModes) {
      const std::size_t m = mode_index(mode);
      const eval::StrideCurves& real = comparison.real[m];
      const eval::StrideCurves& simulated = comparison.simulated[m];
      for (std::size_t c = 0; c < kChannelNames.size() && !real.mean.empty() && !simulated.mean.empty(); ++c) {
        const std::size_t points = real.mean[c].size();
        for (std::size_t p = 0; p < points; ++p) {
          out << formats::to_string(mode) << ',' << kChannelNames[c] << ','
              << 100.0 * static_cast<double>(p) / static_cast<double>(points - 1) << ',' << real.mean[c][p] << ','
              << simulated.mean[c][p] << '\n';
        }
      }
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-realism: compares the simulator's stride-normalised mean sagittal angular rate and accelerations\n"
      "with the same curves measured from HuGaDB, per mode (level walking, stair ascent, stair descent)."};
  Request request;
  app.add_option("--hugadb", request.hugadb_dir, "HuGaDB folder (with Data/ and corrupted_gyro.tsv)")->required();
  app.add_option("--subjects", request.subjects_text, "only these subjects, e.g. 1,2,3 (default: all)");
  app.add_option("--sensor-height-m", request.sensor_height_m, "simulated sensor height above the ankle (mid-shin)")
      ->capture_default_str();
  app.add_option("--json", request.json_path, "write the comparison as JSON");
  app.add_option("--plot", request.plot_path, "draw the curves into this SVG file");
  app.add_option("--curves-csv", request.csv_path, "write the mean curves (mode, channel, point, hugadb, sim) as CSV");
  app.add_option("--require-gyro-correlation", request.required_correlation,
                 "exit 1 if the sagittal angular rate correlates less than this in any mode");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }

  bool meets = false;
  try {
    const Comparison comparison = compare(request);
    meets = print_table(comparison, request.required_correlation);
    if (!request.json_path.empty()) {
      write_json(comparison, request.json_path);
    }
    if (!request.plot_path.empty()) {
      plot::write_svg(comparison_figure(comparison.real, comparison.simulated), request.plot_path);
    }
    if (!request.csv_path.empty()) {
      write_curves_csv(comparison, request.csv_path);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-realism: %s\n", e.what());
    return 2;
  }
  if (!meets && request.required_correlation > 0.0) {
    std::printf("gait-realism: sagittal angular rate correlation below %.2f in some mode\n",
                request.required_correlation);
    return 1;
  }
  return 0;
}
