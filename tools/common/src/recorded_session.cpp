#include "gaitdds/tools/recorded_session.hpp"

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/tools/mode_conversion.hpp"

namespace gaitdds::tools {
namespace {

namespace mcap = offline::formats::mcap;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kMaxFilledGap = 200;  // longer gaps (1 s at 200 Hz) are a new stretch, not missing rows

// Seconds of a µs count, correctly rounded (25000 µs → 0.025, where × 1e-6 gives 0.024999999999999998).
double seconds_of_us(std::uint64_t us) { return static_cast<double>(us) / 1e6; }

const char* status_name(msg::EstimateStatus status) {
  const auto i = static_cast<std::size_t>(status);
  return i < offline::formats::kEstimateStatusNames.size() ? offline::formats::kEstimateStatusNames[i] : "unknown";
}

template <typename PubSubType, typename T>
bool decode(const mcap::Message& m, T& sample, RecordedSession& in) {
  const bool ok = service::from_cdr<PubSubType>(m.data, sample);
  in.undecodable += ok ? 0U : 1U;
  return ok;
}

}  // namespace

RecordedSession read_recorded_session(const std::vector<std::string>& paths,
                                      const std::function<void(const std::string&)>& warn) {
  RecordedSession in;
  for (const std::string& path : paths) {
    const mcap::Contents c = mcap::read_file(path);
    if (!c.complete) {
      warn(path + ": " + c.truncation + "; using the " + std::to_string(c.messages.size()) + " messages before it");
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

std::string side_of_device_id(const std::string& device_id) {
  return device_id.starts_with("left") ? "left" : device_id.starts_with("right") ? "right" : "";
}

std::string choose_device(const RecordedSession& in, const std::string& requested) {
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

offline::formats::Recording to_recording(const RecordedSession& in, const std::string& device, double sample_rate_hz,
                                         SampleTimes& time_of_sample) {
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

offline::formats::EstimateTable to_estimate_table(const RecordedSession& in, const std::string& device,
                                                  const SampleTimes& time_of_sample) {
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

}  // namespace gaitdds::tools
