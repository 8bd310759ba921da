// gait-export: the recorder's MCAP files → the labelled-recording CSV format
// (docs/recorder.md#gait-export), so that live recordings can be labelled
// (gait-label) and trained on; --estimates writes the services' answers
// instead, for gait-eval --recorded-estimates; --summary says what a file
// holds and whether it was closed properly or cut by a crash.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "gaitdds/tools/recorded_session.hpp"

namespace {

using namespace gaitdds;
using namespace gaitdds::tools;
namespace mcap = offline::formats::mcap;

void print_summary(const std::string& path) {
  const mcap::Contents c = mcap::read_file(path);
  std::map<std::uint16_t, std::size_t> counts;
  std::uint64_t first = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t last = 0;
  for (const mcap::Message& m : c.messages) {
    ++counts[m.channel_id];
    first = std::min(first, m.log_time_ns);
    last = std::max(last, m.log_time_ns);
  }
  std::printf("%s: %s, %zu messages", path.c_str(), c.complete ? "complete" : ("cut: " + c.truncation).c_str(),
              c.messages.size());
  if (!c.messages.empty()) {
    std::printf(", log time %llu .. %llu ns (%.3f s)", static_cast<unsigned long long>(first),
                static_cast<unsigned long long>(last), static_cast<double>(last - first) * 1e-9);
  }
  std::printf("\n");
  for (const auto& [id, channel] : c.channels) {
    const std::string schema = c.schemas.contains(channel.schema_id) ? c.schemas.at(channel.schema_id).name : "";
    std::printf("  %-18s %-32s %8zu\n", channel.topic.c_str(), schema.c_str(), counts[id]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gait-export: the recorder's MCAP files → a labelled-recording CSV (+ YAML) of one device: IMU, foot force\n"
      "sensors and mode-button presses, labels empty (gait-label adds them). --estimates writes the services'\n"
      "answers instead (gait-eval --recorded-estimates scores them). --summary describes the files."};
  std::vector<std::string> inputs;
  std::string out_path, device_id, side, subject = "unknown";
  double sample_rate_hz = 200.0;
  bool summary = false;
  bool estimates = false;
  app.add_option("recordings", inputs, "MCAP files of one session, in order (rotated files: all of them)")->required();
  app.add_option("--out", out_path, "CSV to write (its .yaml goes beside it)");
  app.add_option("--device-id", device_id, "device to export (needed when the recording has several)");
  app.add_option("--side", side, "left or right (default: from a device id starting with left/right)");
  app.add_option("--subject", subject, "subject id for the metadata")->capture_default_str();
  app.add_option("--sample-rate-hz", sample_rate_hz, "the MCU's sample rate")->capture_default_str();
  app.add_flag("--summary", summary, "print what each file holds instead of exporting");
  app.add_flag("--estimates", estimates,
               "write the gait/phase and gait/mode answers to each sample (a CSV, docs/recorder.md) instead of the "
               "recording");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    if (summary) {
      for (const std::string& path : inputs) {
        print_summary(path);
      }
      return 0;
    }
    if (out_path.empty()) {
      throw std::runtime_error("--out: required unless --summary");
    }
    const RecordedSession in = read_recorded_session(
        inputs, [](const std::string& warning) { std::fprintf(stderr, "gait-export: %s\n", warning.c_str()); });
    const std::string device = choose_device(in, device_id);
    SampleTimes time_of_sample;
    if (estimates) {
      (void)to_recording(in, device, sample_rate_hz, time_of_sample);
      const offline::formats::EstimateTable table = to_estimate_table(in, device, time_of_sample);
      if (table.rows.empty()) {
        throw std::runtime_error("the recording has no gait/phase or gait/mode answers for '" + device + "'");
      }
      offline::formats::write_estimate_table(table, out_path);
      std::printf("gait-export: wrote %s: answers to %zu samples of %s (%zu undecodable messages skipped)\n",
                  out_path.c_str(), table.rows.size(), device.c_str(), in.undecodable);
      return 0;
    }
    if (side.empty()) {  // from the device id, e.g. "left_shank"
      side = side_of_device_id(device);
    }
    if (side.empty()) {
      throw std::runtime_error("--side: give left or right (cannot tell from device id '" + device + "')");
    }
    if (side != "left" && side != "right") {
      throw std::runtime_error("--side: must be left or right, got '" + side + "'");
    }
    offline::formats::Recording r = to_recording(in, device, sample_rate_hz, time_of_sample);
    r.metadata = {
        device, side, subject, sample_rate_hz, "gait-export of " + inputs.front(), core::signal::MountingConfig{}};
    offline::formats::write_recording(r, out_path);
    std::printf("gait-export: wrote %s: %zu rows of %s (%zu undecodable messages skipped)\n", out_path.c_str(),
                r.size(), device.c_str(), in.undecodable);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-export: %s\n", e.what());
    return 2;
  }
  return 0;
}
