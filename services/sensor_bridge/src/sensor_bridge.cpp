#include "gaitdds/sensor_bridge/sensor_bridge.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <optional>
#include <string>

#include "gaitdds/mcu_link/serial_link.hpp"
#include "gaitdds/mcu_link/udp_link.hpp"
#include "gaitdds/sensor_bridge/estimate_parts.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::sensor_bridge {
namespace {

using service::monotonic_ns;
using service::realtime_ns;
namespace topics = service::topics;
namespace profiles = service::profiles;

// What is wrong with a profile's lifespan for the gate's max_age, if anything.
std::optional<std::string> lifespan_problem(const char* profile, const eprosima::fastrtps::Duration_t& lifespan,
                                            std::chrono::milliseconds max_age) {
  if (lifespan == eprosima::fastrtps::c_TimeInfinite) {
    return std::string(profile) + " lifespan: infinite, must be at most " + std::to_string(kMaxLifespan.count()) +
           " ms";
  }
  const std::int64_t lifespan_ms = (lifespan.to_ns() + 500'000) / 1'000'000;
  if (lifespan_ms < max_age.count() || lifespan_ms > kMaxLifespan.count()) {
    return std::string(profile) + " lifespan: " + std::to_string(lifespan_ms) +
           " ms, must be between downlink.max_age_ms (" + std::to_string(max_age.count()) + ") and " +
           std::to_string(kMaxLifespan.count()) + " ms";
  }
  return std::nullopt;
}

// Start-up check of one estimate writer profile's and downlink reader
// profile's lifespans against max_age.
void check_estimate_lifespans(service::DdsSession& session, const std::string& profiles_file,
                              const char* writer_profile, const char* reader_profile,
                              std::chrono::milliseconds max_age) {
  service::fdds::DataWriterQos writer;
  service::fdds::DataReaderQos reader;
  if (session.publisher().get_datawriter_qos_from_profile(writer_profile, writer) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ||
      session.subscriber().get_datareader_qos_from_profile(reader_profile, reader) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw service::StartupError(profiles_file + ": no " + writer_profile + " or " + reader_profile + " profile");
  }
  if (const auto problem = lifespan_problem(writer_profile, writer.lifespan().duration, max_age)) {
    throw service::StartupError(profiles_file + ": " + *problem);
  }
  if (reader.lifespan().duration != eprosima::fastrtps::c_TimeInfinite) {
    throw service::StartupError(profiles_file + ": " + reader_profile +
                                " lifespan: must be infinite (a reader's lifespan compares the companion's wall "
                                "clock with the bridge's; downlink.max_age_ms judges age on the bridge's own)");
  }
}

WriterId writer_id(const service::fdds::InstanceHandle_t& handle) {
  WriterId id{};
  const std::uint8_t* bytes = handle.value;
  std::copy(bytes, bytes + id.size(), id.begin());
  return id;
}

}  // namespace

std::unique_ptr<mcu_link::ByteLink> open_link(const BridgeConfig& config) {
  if (config.serial) {
    return std::make_unique<mcu_link::SerialLink>(config.serial->device, config.serial->baud_rate);
  }
  std::optional<mcu_link::UdpEndpoint> mcu;
  if (config.udp->mcu) {
    mcu = mcu_link::UdpEndpoint::parse(*config.udp->mcu);
  }
  return std::make_unique<mcu_link::UdpLink>(mcu_link::UdpEndpoint::parse(config.udp->listen), mcu);
}

SensorBridge::SensorBridge(BridgeConfig config, std::unique_ptr<mcu_link::ByteLink> link)
    : config_(std::move(config)),
      link_(std::move(link)),
      decoder_([this](const mcu_link::Message& m) { on_message(m); }, config_.link_key),
      encoder_(mcu_link::FrameEncoder::starting_now(config_.link_key)),
      devices_(make_devices(config_)),
      devices_by_id_(index_by_id(devices_)),
      session_(service::named_participant(config_.common.dds, "sensor_bridge")),
      imu_(session_, config_.batch_topics,
           [this](const msg::ImuSample& sample) {
             ++counters_.imu_published;
             if (history_) {
               history_->keep(sample);
             }
           }),
      contact_writer_(session_, topics::kContact, profiles::kLabelWriter),
      contact_bundle_writer_(session_, topics::kContactBundle),
      label_writer_(session_, topics::kModeLabel, profiles::kLabelWriter),
      phase_reader_(
          session_, topics::kPhase, profiles::kDownlinkReader,
          {.on_sample = [this](const msg::GaitPhaseEstimate& e, const service::fdds::SampleInfo& i) { on_phase(e, i); },
           .on_deadline_missed = {},
           .on_writer_change = [this](const service::WriterChange& c) { on_writer_change(EstimateTopic::Phase, c); }}),
      mode_reader_(
          session_, topics::kMode, profiles::kDownlinkReader,
          {.on_sample = [this](const msg::ModeEstimate& e, const service::fdds::SampleInfo& i) { on_mode(e, i); },
           .on_deadline_missed = {},
           .on_writer_change = [this](const service::WriterChange& c) { on_writer_change(EstimateTopic::Mode, c); }}),
      status_(
          session_, "sensor_bridge", "", [this] { return snapshot(); }, config_.common.status_period) {
  const std::string& profiles_file = config_.common.dds.profiles_file;
  const std::string profiles_source = profiles_file.empty() ? "FASTRTPS_DEFAULT_PROFILES_FILE" : profiles_file;
  check_estimate_lifespans(session_, profiles_source, profiles::kEstimateWriter, profiles::kDownlinkReader,
                           config_.downlink.max_age);
  if (config_.batch_topics) {
    check_estimate_lifespans(session_, profiles_source, profiles::kEstimateBatchWriter, profiles::kDownlinkBatchReader,
                             config_.downlink.max_age);
  }
  if (config_.imu_history_samples() > 0) {
    std::vector<std::string> ids;
    for (const DeviceConfig& d : config_.devices) {
      ids.push_back(d.device_id);
    }
    history_ = std::make_unique<ImuHistoryStore>(ids, config_.imu_history_samples());
    history_writer_ = std::make_unique<HistoryWriter>(session_, topics::kImuHistory, profiles::kHistoryWriter);
    history_request_reader_ = std::make_unique<HistoryRequestReader>(
        session_, topics::kImuHistoryRequest, profiles::kHistoryRequestReader,
        service::ReaderCallbacks<msg::ImuHistoryRequest>{
            .on_sample = [this](const msg::ImuHistoryRequest& r,
                                const service::fdds::SampleInfo&) { on_history_request(r); },
            .on_deadline_missed = {},
            .on_writer_change = {}});
  }
  if (config_.batch_topics) {
    phase_batch_reader_ = batch_reader<msg::GaitPhaseEstimateBatch, PhaseBatchReader>(
        topics::kPhaseBatch, EstimateTopic::Phase, &SensorBridge::on_phase);
    mode_batch_reader_ = batch_reader<msg::ModeEstimateBatch, ModeBatchReader>(topics::kModeBatch, EstimateTopic::Mode,
                                                                               &SensorBridge::on_mode);
  }
  watchdog_ = std::thread([this] { watchdog_loop(); });
}

template <typename Batch, typename Reader, typename Estimate>
std::unique_ptr<Reader> SensorBridge::batch_reader(const char* topic, EstimateTopic estimate_topic,
                                                   OnEstimate<Estimate> on_estimate) {
  return std::make_unique<Reader>(
      session_, topic, profiles::kDownlinkBatchReader,
      service::ReaderCallbacks<Batch>{
          .on_sample =
              [this, on_estimate](const Batch& batch, const service::fdds::SampleInfo& info) {
                for (const Estimate& estimate : batch.estimates()) {
                  (this->*on_estimate)(estimate, info);
                }
              },
          .on_deadline_missed = {},
          .on_writer_change =
              [this, estimate_topic](const service::WriterChange& c) { on_writer_change(estimate_topic, c); }});
}

// The gates exist before the estimate readers do: a liveliness event may
// arrive while the constructor is still running.
std::map<std::uint8_t, SensorBridge::Device> SensorBridge::make_devices(const BridgeConfig& config) {
  const std::int64_t now = monotonic_ns();
  std::map<std::uint8_t, Device> devices;
  for (const DeviceConfig& d : config.devices) {
    Device device{&d, UplinkChecker(d), DownlinkGate(d.index, config.downlink, config.estimate_bounds, now),
                  core::online::SampleRateMonitor(config.downlink.sample_rate_hz),
                  PressPlacement(config.downlink.sample_rate_hz)};
    device.gate.set_publishers_alive(false);  // until both estimate writers are followed
    devices.emplace(d.index, std::move(device));
  }
  return devices;
}

SensorBridge::~SensorBridge() {
  stopping_ = true;
  watchdog_.join();
  status_.stop();
}

void SensorBridge::run(service::ShutdownSignal& stop) {
  spdlog::info("link: {}, {}", link_->describe(),
               config_.link_key ? "frames authenticated (protocol version 2, link.auth_key_file)"
                                : "frames not authenticated (protocol version 1)");
  if (imu_.batching()) {
    spdlog::info("gait/imu in batches (batch_topics): {} out, answers on {} and {}", topics::kImuBatch,
                 topics::kPhaseBatch, topics::kModeBatch);
  }
  if (config_.udp && !config_.link_key) {
    spdlog::warn(
        "link.auth_key_file is not set: whoever can send to {} can send samples for the MCU, if it knows its "
        "address (docs/security.md)",
        config_.udp->listen);
  }
  if (config_.udp && !config_.udp->mcu) {
    spdlog::warn(
        "link.udp.mcu is not set: datagrams from any sender are taken for the MCU's (development only; "
        "docs/security.md)");
  }
  std::array<std::uint8_t, 4096> buffer{};
  while (!stop.requested()) {
    if (read_link(buffer, std::chrono::milliseconds(100)) == 0 || !imu_.batching()) {
      continue;
    }
    // What the link already holds joins the batch before it leaves.
    while (imu_.has_pending() && read_link(buffer, std::chrono::milliseconds(0)) > 0) {
    }
    imu_.flush();
  }
  if (imu_.batching()) {
    spdlog::info("gait/imu_batch: {} samples in {} batches", counters_.imu_published.load(), imu_.batches_written());
  }
}

std::size_t SensorBridge::read_link(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  const mcu_link::ReadResult result = link_->read(buffer, timeout);
  if (result.link_up != link_was_up_) {
    link_was_up_ = result.link_up;
    if (link_was_up_) {
      spdlog::info("link up: {} (reconnects so far: {})", link_->describe(), link_->reconnects());
    } else {
      std::lock_guard lock(mutex_);
      warnings_.warn_now("link down: " + link_->describe() + "; reconnecting");
    }
  }
  if (link_->foreign_datagrams() != foreign_before_) {
    foreign_before_ = link_->foreign_datagrams();
    std::lock_guard lock(mutex_);
    warnings_.warn(foreign_log_, "datagram from " + link_->last_foreign_sender() +
                                     ", which is not the MCU (link.udp.mcu): dropped (" +
                                     std::to_string(foreign_before_) + " so far)");
  }
  decoder_.feed(std::span<const std::uint8_t>(buffer.data(), result.bytes));
  if (decoder_.counters().rejected_frames() != rejected_before_) {
    rejected_before_ = decoder_.counters().rejected_frames();
    std::lock_guard lock(mutex_);
    warnings_.warn(decode_log_, std::string("bad frame from the MCU: ") + decoder_.last_error() + " (" +
                                    std::to_string(rejected_before_) + " rejected so far)");
  }
  return result.bytes;
}

void SensorBridge::on_message(const mcu_link::Message& message) {
  std::visit([this](const auto& m) { handle(m); }, message);
}

SensorBridge::Device* SensorBridge::device_by_index(std::uint8_t index) {
  const auto found = devices_.find(index);
  if (found != devices_.end()) {
    return &found->second;
  }
  ++counters_.unknown_device_frames;
  warnings_.warn(device_log_, "frame for device index " + std::to_string(index) + ", which is not configured: dropped");
  return nullptr;
}

SensorBridge::Device* SensorBridge::device_by_id(const std::string& id) {
  const auto found = devices_by_id_.find(id);
  return found != devices_by_id_.end() ? found->second : nullptr;
}

std::unordered_map<std::string, SensorBridge::Device*> SensorBridge::index_by_id(
    std::map<std::uint8_t, Device>& devices) {
  std::unordered_map<std::string, Device*> by_id;
  for (auto& [index, device] : devices) {
    by_id.emplace(device.config->device_id, &device);
  }
  return by_id;
}

// A warning (rate-limited) while a device's measured rate is off; only once
// it is known, so the first half second after a start stays quiet.
void SensorBridge::report_rate(const Device& device, std::uint32_t seq, bool rate_ok) {
  const std::optional<double> rate = device.rate.rate_hz();
  if (rate_ok || !rate) {
    return;
  }
  char text[160];
  std::snprintf(text, sizeof text,
                "%s: the MCU samples at %.1f Hz (seq %u), the models need %.0f Hz ± 2 %%: downlink invalid",
                device.config->device_id.c_str(), *rate, seq, device.rate.expected_hz());
  warnings_.warn(rate_log_, text);
}

// Counters and (rate-limited) warnings for what the uplink check found.
void SensorBridge::count_and_report(const Device& device, std::uint32_t seq, const CheckedImuSample& sample) {
  using Kind = core::online::SequenceStep::Kind;
  const std::string& id = device.config->device_id;
  if (sample.step.kind == Kind::Gap || sample.step.kind == Kind::Restart) {
    ++counters_.sequence_gaps;
    counters_.missing_samples += sample.step.missing;
    warnings_.warn(sequence_log_,
                   id + ": " +
                       (sample.step.kind == Kind::Gap
                            ? std::to_string(sample.step.missing) + " samples missing before seq " + std::to_string(seq)
                            : "sequence restarted at " + std::to_string(seq) + " (MCU reset?)"));
  }
  if (sample.time_backwards) {
    ++counters_.time_backwards;
    warnings_.warn(sequence_log_, id + ": MCU time went backwards at seq " + std::to_string(seq));
  }
  if (sample.read_error) {
    ++counters_.invalid_values;
    warnings_.warn(value_log_, id + ": MCU reports an IMU read error at seq " + std::to_string(seq));
  }
  if (sample.imu.acc_saturated || sample.imu.gyro_saturated) {
    ++counters_.saturated_samples;
  }
}

void SensorBridge::handle(const mcu_link::ImuSampleMessage& m) {
  ++counters_.imu_frames;
  const std::int64_t now = monotonic_ns();
  msg::ImuSample sample;
  {
    std::lock_guard lock(mutex_);
    Device* device = device_by_index(m.device_index);
    if (device == nullptr) {
      return;
    }
    const std::optional<std::uint32_t> previous = device->uplink.last_seq();
    const std::optional<CheckedImuSample> checked = device->uplink.check(m);
    if (!checked) {
      ++counters_.duplicate_samples;
      warnings_.warn(sequence_log_, device->config->device_id + ": duplicate or late sample seq " +
                                        std::to_string(m.seq) + " dropped (last was " +
                                        std::to_string(previous.value_or(0)) + ")");
      return;
    }
    if (checked->step.kind == core::online::SequenceStep::Kind::Restart) {
      device->gate.restart_sequence();
      device->rate.restart();
      device->presses.restart();
    }
    device->presses.imu_sample(m.seq, m.mcu_time_us);
    count_and_report(*device, m.seq, *checked);
    const bool rate_ok = device->rate.add(m.seq, m.mcu_time_us);
    report_rate(*device, m.seq, rate_ok);
    device->gate.sample_received(m.seq, now,
                                 {.input_fault = (checked->flags & msg::SAMPLE_FLAG_VALUE_INVALID) != 0,
                                  .saturated = checked->imu.acc_saturated || checked->imu.gyro_saturated,
                                  .rate_ok = rate_ok});
    sample.device_id(device->config->device_id);
    sample.seq(m.seq);
    sample.mcu_time_us(m.mcu_time_us);
    sample.acc_mps2(checked->imu.acc_mps2);
    sample.gyro_radps(checked->imu.gyro_radps);
    sample.flags(checked->flags);
  }
  sample.host_time_ns(realtime_ns());
  imu_.publish(sample);
}

void SensorBridge::on_history_request(const msg::ImuHistoryRequest& request) {
  const std::string id = request.device_id().to_string();
  if (config_.device_by_id(id) == nullptr) {
    std::lock_guard lock(mutex_);
    warnings_.warn(history_log_, "a history request from '" + request.requester().to_string() + "' for device '" + id +
                                     "', which is not in devices: ignored");
    return;
  }
  const msg::ImuHistory history = history_->history_of(id);
  if (history.samples().empty()) {
    return;  // nothing published yet: the requester asks again
  }
  if (history_writer_->write(history)) {
    ++counters_.histories_sent;
  }
}

void SensorBridge::handle(const mcu_link::FootForceMessage& m) {
  msg::ContactSample sample;
  {
    std::lock_guard lock(mutex_);
    const Device* device = device_by_index(m.device_index);
    if (device == nullptr) {
      return;
    }
    const double scale = device->config->force_newton_per_count;
    sample.device_id(device->config->device_id);
    sample.heel_force(m.force_counts[0] * scale);
    sample.ball_force(m.force_counts[1] * scale);
    sample.toe_force(m.force_counts[2] * scale);
  }
  sample.seq(m.seq);
  sample.mcu_time_us(m.mcu_time_us);
  sample.host_time_ns(realtime_ns());
  sample.flags(m.status != 0 ? msg::SAMPLE_FLAG_VALUE_INVALID : 0U);
  if (contact_writer_.write(sample)) {
    contact_bundle_writer_.add(sample);
  }
}

void SensorBridge::handle(const mcu_link::ModeButtonMessage& m) {
  msg::ModeLabel label;
  {
    std::lock_guard lock(mutex_);
    const Device* device = device_by_index(m.device_index);
    if (device == nullptr) {
      return;
    }
    if (m.mode > 2) {
      ++counters_.invalid_values;
      warnings_.warn(value_log_, device->config->device_id + ": mode button sent mode " + std::to_string(m.mode) +
                                     " (only 0 LW, 1 SA, 2 SD exist): dropped");
      return;
    }
    const std::optional<std::uint32_t> sample = device->presses.sample_of_press(m.mcu_time_us);
    if (!sample) {
      ++counters_.invalid_values;
      warnings_.warn(value_log_, device->config->device_id + ": mode button press " + std::to_string(m.press_seq) +
                                     " before any IMU sample: dropped (it refers to no sample)");
      return;
    }
    label.device_id(device->config->device_id);
    label.seq(*sample);
  }
  label.mcu_time_us(m.mcu_time_us);
  label.host_time_ns(realtime_ns());
  label.mode(static_cast<msg::LocomotionMode>(m.mode));
  label.slope_known(m.slope_known != 0);
  label.slope_deg(m.slope_centideg / 100.0);
  label_writer_.write(label);
}

void SensorBridge::handle(const mcu_link::EstimateMessage&) {
  std::lock_guard lock(mutex_);
  ++counters_.invalid_values;
  warnings_.warn(value_log_, "the MCU sent a downlink (estimate) message upstream: dropped");
}

void SensorBridge::on_phase(const msg::GaitPhaseEstimate& e, const service::fdds::SampleInfo& info) {
  std::optional<mcu_link::EstimateMessage> out;
  {
    std::lock_guard lock(mutex_);
    Device* device = device_by_id(e.device_id().to_string());
    if (device != nullptr && from_followed_writer(EstimateTopic::Phase, device->config->device_id, info)) {
      out = device->gate.on_phase(phase_part(e), monotonic_ns());
      warn_if_implausible(out);
    }
  }
  send(out);
}

void SensorBridge::on_mode(const msg::ModeEstimate& e, const service::fdds::SampleInfo& info) {
  std::optional<mcu_link::EstimateMessage> out;
  {
    std::lock_guard lock(mutex_);
    Device* device = device_by_id(e.device_id().to_string());
    if (device != nullptr && from_followed_writer(EstimateTopic::Mode, device->config->device_id, info)) {
      out = device->gate.on_mode(mode_part(e), monotonic_ns());
      warn_if_implausible(out);
    }
  }
  send(out);
}

void SensorBridge::warn_if_implausible(const std::optional<mcu_link::EstimateMessage>& frame) {
  const std::uint16_t failed = frame ? frame->invalid_reasons & core::online::estimate_check::kAll : 0;
  if (failed != 0) {
    warnings_.warn(check_log_, "device index " + std::to_string(frame->device_index) + ": estimate for sample " +
                                   std::to_string(frame->source_seq) +
                                   " sent invalid: " + core::online::describe_failed_checks(failed));
  }
}

const char* SensorBridge::topic_name(EstimateTopic topic) {
  return topic == EstimateTopic::Phase ? topics::kPhase : topics::kMode;
}

bool SensorBridge::from_followed_writer(EstimateTopic topic, const std::string& device_id,
                                        const service::fdds::SampleInfo& info) {
  const EstimateWriters::Sample sample = writers_of(topic).on_sample(device_id, writer_id(info.publication_handle));
  if (sample == EstimateWriters::Sample::kFollowed) {
    return true;
  }
  update_publisher_state();
  if (sample == EstimateWriters::Sample::kRevived) {
    spdlog::info("{}: the {} publisher is back: a sample of it arrived after its liveliness was reported lost",
                 device_id, topic_name(topic));
    return true;
  }
  if (sample == EstimateWriters::Sample::kAdopted) {
    spdlog::info("{}: following the {} publisher {}", device_id, topic_name(topic),
                 service::guid_text(info.publication_handle));
    return true;
  }
  warnings_.warn(intruder_log_, std::string("ALARM: a second publisher on ") + topic_name(topic) + " for " + device_id +
                                    " (" + service::guid_text(info.publication_handle) +
                                    "): its estimates are dropped and the downlink is invalid while both are alive");
  return false;
}

void SensorBridge::on_writer_change(EstimateTopic topic, const service::WriterChange& change) {
  using Kind = service::WriterChange::Kind;
  std::lock_guard lock(mutex_);
  EstimateWriters& writers = writers_of(topic);
  const WriterId id = writer_id(change.writer);
  std::vector<std::string> followed_before;
  for (const auto& [index, device] : devices_) {
    if (writers.followed_alive(device.config->device_id)) {
      followed_before.push_back(device.config->device_id);
    }
  }
  switch (change.kind) {
    case Kind::kMatched:
      writers.matched(id);
      spdlog::info("matched a {} publisher: {}", topic_name(topic), service::guid_text(change.writer));
      break;
    case Kind::kUnmatched:
      writers.unmatched(id);
      break;
    case Kind::kAlive:
      writers.liveliness_regained(id);
      break;
    case Kind::kNotAlive:
      writers.liveliness_lost(id);
      break;
  }
  for (const std::string& device_id : followed_before) {
    if (!writers.followed_alive(device_id)) {
      warnings_.warn_now(device_id + ": lost the " + topic_name(topic) +
                         " publisher: downlink invalid until it or its successor is back");
    }
  }
  update_publisher_state();
}

bool SensorBridge::followed_alive(const std::string& device_id) const {
  return phase_writers_.followed_alive(device_id) && mode_writers_.followed_alive(device_id);
}

bool SensorBridge::intruded(const std::string& device_id) const {
  return phase_writers_.intruded(device_id) || mode_writers_.intruded(device_id);
}

void SensorBridge::update_publisher_state() {
  for (auto& [index, device] : devices_) {
    device.gate.set_publishers_alive(followed_alive(device.config->device_id));
    device.gate.set_publisher_alarm(intruded(device.config->device_id));
  }
}

void SensorBridge::watchdog_loop() {
  const auto period = config_.downlink.watchdog_period;
  auto next = std::chrono::steady_clock::now();
  while (!stopping_) {
    next += period;
    std::this_thread::sleep_until(next);
    std::vector<mcu_link::EstimateMessage> due;
    {
      std::lock_guard lock(mutex_);
      const std::int64_t now = monotonic_ns();
      for (auto& [index, device] : devices_) {
        if (auto m = device.gate.on_tick(now)) {
          due.push_back(*m);
        }
      }
    }
    for (const auto& m : due) {
      send(m);
    }
    if (std::chrono::steady_clock::now() > next + 10 * period) {
      next = std::chrono::steady_clock::now();  // we were descheduled for long: do not burst to catch up
    }
  }
}

void SensorBridge::send(const std::optional<mcu_link::EstimateMessage>& message) {
  if (!message) {
    return;
  }
  if (message->valid != 0) {
    ++counters_.downlink_valid;
    round_trip_.add(static_cast<double>(message->age_us));
  } else {
    ++counters_.downlink_invalid;
  }
  // One sender at a time, so that authenticated frames leave in counter order.
  std::lock_guard lock(downlink_mutex_);
  if (link_->write(encoder_.encode(*message)) == mcu_link::WriteResult::NotSent) {
    ++counters_.downlink_write_failures;
  }
}

service::StatusSnapshot SensorBridge::snapshot() {
  service::StatusSnapshot s;
  const mcu_link::DecoderCounters decoded = decoder_.counters();
  s.samples_in = counters_.imu_frames;
  s.samples_out = counters_.imu_published;
  std::lock_guard lock(mutex_);
  std::uint64_t unknown_sample_estimates = 0;
  bool publishers_trusted = true;
  for (const auto& [index, device] : devices_) {
    unknown_sample_estimates += device.gate.unknown_sample_estimates();
    const std::string& id = device.config->device_id;
    publishers_trusted = publishers_trusted && followed_alive(id) && !intruded(id);
  }
  s.samples_rejected = decoded.rejected_frames() + counters_.unknown_device_frames + counters_.duplicate_samples +
                       counters_.invalid_values + unknown_sample_estimates + phase_writers_.intruder_samples() +
                       mode_writers_.intruder_samples() + link_->foreign_datagrams();
  s.sequence_gaps = counters_.sequence_gaps;
  s.deadline_misses = phase_reader_.counters().deadline_misses + mode_reader_.counters().deadline_misses;
  if (phase_batch_reader_) {
    s.deadline_misses +=
        phase_batch_reader_->counters().deadline_misses + mode_batch_reader_->counters().deadline_misses;
  }
  const service::LatencySummary round_trip = round_trip_.take();
  s.latency_median_us = round_trip.median_us;
  s.latency_max_us = round_trip.max_us;
  const bool healthy = !warnings_.any() && publishers_trusted && round_trip.count > 0;
  s.state = counters_.imu_frames == 0 ? msg::SERVICE_STARTING : healthy ? msg::SERVICE_RUNNING : msg::SERVICE_DEGRADED;
  core::online::ReasonCounts invalid;
  for (const auto& [index, device] : devices_) {
    invalid.merge(device.gate.invalid_by_reason());
  }
  s.refused_by_reason = invalid.counts();
  const std::string warning = warnings_.take();
  const std::uint64_t histories = counters_.histories_sent.load();
  const std::uint64_t batches = imu_.batches_written();
  s.message = warning.empty() ? "downlink valid " + std::to_string(counters_.downlink_valid.load()) + ", invalid " +
                                    std::to_string(counters_.downlink_invalid.load()) +
                                    (histories > 0 ? ", " + std::to_string(histories) + " histories sent" : "") +
                                    (batches > 0 ? ", samples in " + std::to_string(batches) + " batches" : "")
                              : warning;
  return s;
}

}  // namespace gaitdds::sensor_bridge
