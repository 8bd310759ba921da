// gait-export: the recorder's MCAP files → the labelled-recording CSV format
// (docs/recorder.md#gait-export), so that live recordings can be labelled
// (gait-label) and trained on; --estimates writes the services' answers
// instead, for gait-eval --recorded-estimates; --summary says what a file
// holds and whether it was closed properly or cut by a crash.
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/estimate_table.hpp"
#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "gaitdds/tools/mode_conversion.hpp"

namespace {

using namespace gaitdds;
namespace mcap = offline::formats::mcap;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kMaxFilledGap = 200;  // longer gaps (1 s at 200 Hz) are a new stretch, not missing rows

struct Inputs {
  std::vector<msg::ImuSample> imu;                                              // in recorded order
  std::map<std::pair<std::string, std::uint32_t>, msg::ContactSample> contact;  // by (device, seq)
  std::vector<msg::ModeLabel> presses;
  std::vector<msg::GaitPhaseEstimate> phase;
  std::vector<msg::ModeEstimate> mode;
  std::size_t undecodable = 0;
};

// One IMU sample of a device: its sequence number and the bridge's receipt
// time, which every answer to it carries too (seq alone repeats after an MCU
// restart).
using SampleKey = std::pair<std::uint32_t, std::int64_t>;

template <typename PubSubType, typename T>
bool decode(const mcap::Message& m, T& sample, Inputs& in) {
  const bool ok = service::from_cdr<PubSubType>(m.data, sample);
  in.undecodable += ok ? 0U : 1U;
  return ok;
}

Inputs read_inputs(const std::vector<std::string>& paths) {
  Inputs in;
  for (const std::string& path : paths) {
    const mcap::Contents c = mcap::read_file(path);
    if (!c.complete) {
      std::fprintf(stderr, "gait-export: %s: %s; using the %zu messages before it\n", path.c_str(),
                   c.truncation.c_str(), c.messages.size());
    }
    for (const mcap::Message& m : c.messages) {
      const std::string& topic = c.channels.at(m.channel_id).topic;
      if (topic == service::topics::kImu) {
        msg::ImuSample s;
        if (decode<msg::ImuSamplePubSubType>(m, s, in)) {
          in.imu.push_back(s);
        }
      } else if (topic == service::topics::kContact) {
        msg::ContactSample s;
        if (decode<msg::ContactSamplePubSubType>(m, s, in)) {
          in.contact[{s.device_id().to_string(), s.seq()}] = s;
        }
      } else if (topic == service::topics::kModeLabel) {
        msg::ModeLabel s;
        if (decode<msg::ModeLabelPubSubType>(m, s, in)) {
          in.presses.push_back(s);
        }
      } else if (topic == service::topics::kPhase) {
        msg::GaitPhaseEstimate s;
        if (decode<msg::GaitPhaseEstimatePubSubType>(m, s, in)) {
          in.phase.push_back(s);
        }
      } else if (topic == service::topics::kMode) {
        msg::ModeEstimate s;
        if (decode<msg::ModeEstimatePubSubType>(m, s, in)) {
          in.mode.push_back(s);
        }
      }
    }
  }
  return in;
}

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

std::string choose_device(const Inputs& in, const std::string& requested) {
  std::set<std::string> devices;
  for (const msg::ImuSample& s : in.imu) {
    devices.insert(s.device_id().to_string());
  }
  for (const msg::GaitPhaseEstimate& s : in.phase) {
    devices.insert(s.device_id().to_string());
  }
  if (!requested.empty()) {
    if (!devices.contains(requested)) {
      throw std::runtime_error("--device-id: no samples of '" + requested + "' in the recording");
    }
    return requested;
  }
  if (devices.size() != 1) {
    std::string list;
    for (const auto& d : devices) {
      list += (list.empty() ? "" : ", ") + d;
    }
    throw std::runtime_error(devices.empty() ? "the recording has no gait/imu or gait/phase samples"
                                             : "several devices (" + list + "): choose one with --device-id");
  }
  return *devices.begin();
}

// One row per sample of the device in recorded order; missing sequence
// numbers (up to kMaxFilledGap) become NaN rows, as the format asks. Time is
// the MCU's clock; after an MCU restart it continues from the host clock.
// Seconds of a µs count, correctly rounded (25000 µs → 0.025, where × 1e-6 gives 0.024999999999999998).
double seconds_of_us(std::uint64_t us) { return static_cast<double>(us) / 1e6; }

offline::formats::Recording to_recording(const Inputs& in, const std::string& device, double sample_rate_hz,
                                         std::map<SampleKey, double>& time_of_sample) {
  offline::formats::Recording r;
  const double period_s = 1.0 / sample_rate_hz;
  const msg::ImuSample* previous = nullptr;
  double time_offset_s = 0.0;
  std::map<std::uint32_t, std::size_t> row_of_seq;
  const auto add_row = [&](double t, const core::signal::Vec3& acc, const core::signal::Vec3& gyro,
                           const msg::ContactSample* c) {
    r.time_s.push_back(t);
    r.acc_mps2.push_back(acc);
    r.gyro_radps.push_back(gyro);
    r.heel_force.push_back(c != nullptr ? c->heel_force() : kNaN);
    r.ball_force.push_back(c != nullptr ? c->ball_force() : kNaN);
    r.toe_force.push_back(c != nullptr ? c->toe_force() : kNaN);
  };
  for (const msg::ImuSample& s : in.imu) {
    if (s.device_id().to_string() != device) {
      continue;
    }
    double t = seconds_of_us(s.mcu_time_us()) + time_offset_s;
    if (previous != nullptr) {
      const std::uint32_t step = s.seq() - previous->seq();
      if (s.seq() <= previous->seq() || t <= r.time_s.back()) {  // MCU restart or clock step
        time_offset_s = r.time_s.back() + static_cast<double>(s.host_time_ns() - previous->host_time_ns()) * 1e-9 -
                        seconds_of_us(s.mcu_time_us());
        t = seconds_of_us(s.mcu_time_us()) + time_offset_s;
        row_of_seq.clear();
      } else if (step > 1 && step <= kMaxFilledGap) {
        for (std::uint32_t k = 1; k < step; ++k) {
          add_row(r.time_s.back() + period_s, {kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}, nullptr);
        }
      }
    }
    const auto contact = in.contact.find({device, s.seq()});
    row_of_seq[s.seq()] = r.time_s.size();
    time_of_sample[{s.seq(), s.host_time_ns()}] = t;
    add_row(t, s.acc_mps2(), s.gyro_radps(), contact == in.contact.end() ? nullptr : &contact->second);
    previous = &s;
  }
  r.phase_percent.assign(r.size(), kNaN);
  r.slope_deg.assign(r.size(), kNaN);
  r.mode.assign(r.size(), offline::formats::ModeLabel::Unlabelled);
  if (in.contact.empty()) {
    r.heel_force.clear();
    r.ball_force.clear();
    r.toe_force.clear();
  }
  if (!in.presses.empty()) {
    r.button.assign(r.size(), offline::formats::ModeLabel::Unlabelled);
    for (const msg::ModeLabel& p : in.presses) {
      const auto row = row_of_seq.find(p.seq());
      if (p.device_id().to_string() == device && row != row_of_seq.end()) {
        r.button[row->second] = tools::to_mode_label(p.mode());
      }
    }
  }
  return r;
}

const char* status_name(msg::EstimateStatus status) {
  const auto i = static_cast<std::size_t>(status);
  return i < offline::formats::kEstimateStatusNames.size() ? offline::formats::kEstimateStatusNames[i] : "unknown";
}

// The answers to each sample of the device, both halves in one row, at the
// sample's time in the exported recording (the MCU's clock without the
// recording's IMU).
offline::formats::EstimateTable to_estimate_table(const Inputs& in, const std::string& device,
                                                  const std::map<SampleKey, double>& time_of_sample) {
  std::map<SampleKey, offline::formats::RecordedAnswer> answers;
  std::map<SampleKey, std::int64_t> last_publish_ns;
  const auto answer_to = [&](const auto& estimate) -> offline::formats::RecordedAnswer& {
    const SampleKey key{estimate.source_seq(), estimate.source_host_time_ns()};
    offline::formats::RecordedAnswer& a = answers[key];
    const auto time = time_of_sample.find(key);
    a.time_s = time != time_of_sample.end() ? time->second : seconds_of_us(estimate.source_mcu_time_us());
    a.seq = estimate.source_seq();
    std::int64_t& publish_ns = last_publish_ns[key];
    publish_ns = std::max(publish_ns, estimate.publish_host_time_ns());
    a.answer_age_ms = static_cast<double>(publish_ns - estimate.source_host_time_ns()) * 1e-6;
    return a;
  };
  for (const msg::GaitPhaseEstimate& e : in.phase) {
    if (e.device_id().to_string() == device) {
      offline::formats::RecordedAnswer& a = answer_to(e);
      a.phase_percent = e.phase_percent();
      a.phase_x = e.phase_x();
      a.phase_y = e.phase_y();
      a.slope_deg = e.slope_deg();
      a.phase_status = status_name(e.status());
      a.phase_failed_checks = e.failed_checks();
    }
  }
  for (const msg::ModeEstimate& e : in.mode) {
    if (e.device_id().to_string() == device) {
      offline::formats::RecordedAnswer& a = answer_to(e);
      a.probabilities = {e.probabilities()[0], e.probabilities()[1], e.probabilities()[2]};
      // An answer without probabilities (a gap, calibrating) names no mode, whatever the field holds.
      const bool has_probabilities =
          std::all_of(a.probabilities.begin(), a.probabilities.end(), [](double p) { return std::isfinite(p); });
      a.mode = has_probabilities ? static_cast<int>(e.mode()) : -1;
      a.mode_status = status_name(e.status());
      a.mode_failed_checks = e.failed_checks();
    }
  }
  offline::formats::EstimateTable table;
  for (auto& [key, answer] : answers) {
    table.rows.push_back(std::move(answer));
  }
  std::stable_sort(table.rows.begin(), table.rows.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  for (std::size_t i = 1; i < table.rows.size(); ++i) {
    if (!(table.rows[i].time_s > table.rows[i - 1].time_s)) {
      throw std::runtime_error("two answers at MCU time " + std::to_string(table.rows[i].time_s) +
                               " s: the MCU restarted and the recording holds no gait/imu to tell its samples apart");
    }
  }
  return table;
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
    const Inputs in = read_inputs(inputs);
    const std::string device = choose_device(in, device_id);
    std::map<SampleKey, double> time_of_sample;
    if (estimates) {
      to_recording(in, device, sample_rate_hz, time_of_sample);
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
      side = device.starts_with("left") ? "left" : device.starts_with("right") ? "right" : "";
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
