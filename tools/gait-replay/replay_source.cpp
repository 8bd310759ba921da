#include "replay_source.hpp"

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gaitdds/offline/formats/mcap.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/tools/mode_conversion.hpp"

namespace gaitdds::tools {

namespace {

bool finite(const core::signal::Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

}  // namespace

ReplaySource read_csv_source(const std::filesystem::path& path, const std::string& device_id) {
  const offline::formats::Recording r = offline::formats::read_recording(path);
  const std::string id = device_id.empty() ? r.metadata.device_id : device_id;
  if (id.empty() || id.size() > 32) {
    throw offline::formats::RecordingError(path.string() + ": device_id '" + id + "' must be 1..32 characters");
  }
  ReplaySource source;
  source.description = path.string() + " (" + id + ")";
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double t = r.time_s[i] - r.time_s.front();
    const auto seq = static_cast<std::uint32_t>(i);
    const auto mcu_time_us = static_cast<std::uint64_t>(std::llround(r.time_s[i] * 1e6));
    if (!finite(r.acc_mps2[i]) || !finite(r.gyro_radps[i])) {
      ++source.skipped;
      continue;
    }
    msg::ImuSample imu;
    imu.device_id(id);
    imu.seq(seq);
    imu.mcu_time_us(mcu_time_us);
    imu.acc_mps2(r.acc_mps2[i]);
    imu.gyro_radps(r.gyro_radps[i]);
    source.events.push_back({t, imu});
    if (r.has_contact() && std::isfinite(r.heel_force[i]) && std::isfinite(r.ball_force[i]) &&
        std::isfinite(r.toe_force[i])) {
      msg::ContactSample contact;
      contact.device_id(id);
      contact.seq(seq);
      contact.mcu_time_us(mcu_time_us);
      contact.heel_force(r.heel_force[i]);
      contact.ball_force(r.ball_force[i]);
      contact.toe_force(r.toe_force[i]);
      source.events.push_back({t, contact});
    }
    if (!r.button.empty() && offline::formats::is_gait_mode(r.button[i])) {
      msg::ModeLabel press;
      press.device_id(id);
      press.seq(seq);
      press.mcu_time_us(mcu_time_us);
      press.mode(tools::to_locomotion_mode(r.button[i]));
      source.events.push_back({t, press});
    }
  }
  return source;
}

ReplaySource read_mcap_source(const std::filesystem::path& path) {
  const offline::formats::mcap::Contents contents = offline::formats::mcap::read_file(path);
  ReplaySource source;
  source.description = path.string() + (contents.complete ? "" : " (cut: " + contents.truncation + ")");
  const auto decode = [&](const offline::formats::mcap::Message& m, auto sample, auto type) {
    if (service::from_cdr<decltype(type)>(m.data, sample)) {
      source.events.push_back({static_cast<double>(m.log_time_ns) * 1e-9, sample});
    } else {
      ++source.skipped;
    }
  };
  for (const offline::formats::mcap::Message& m : contents.messages) {
    const std::string& topic = contents.channels.at(m.channel_id).topic;
    if (topic == service::topics::kImu) {
      decode(m, msg::ImuSample{}, msg::ImuSamplePubSubType{});
    } else if (topic == service::topics::kContact) {
      decode(m, msg::ContactSample{}, msg::ContactSamplePubSubType{});
    } else if (topic == service::topics::kModeLabel) {
      decode(m, msg::ModeLabel{}, msg::ModeLabelPubSubType{});
    }
  }
  std::stable_sort(source.events.begin(), source.events.end(),
                   [](const ReplayEvent& a, const ReplayEvent& b) { return a.time_s < b.time_s; });
  if (!source.events.empty()) {
    const double start = source.events.front().time_s;
    for (ReplayEvent& e : source.events) {
      e.time_s -= start;
    }
  }
  return source;
}

}  // namespace gaitdds::tools
