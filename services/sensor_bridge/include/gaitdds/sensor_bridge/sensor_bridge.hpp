#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>

#include "gaitdds/core/online/sample_rate_monitor.hpp"
#include "gaitdds/mcu_link/byte_link.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/sensor_bridge/bridge_config.hpp"
#include "gaitdds/sensor_bridge/downlink_gate.hpp"
#include "gaitdds/sensor_bridge/estimate_writers.hpp"
#include "gaitdds/sensor_bridge/imu_history_store.hpp"
#include "gaitdds/sensor_bridge/imu_publisher.hpp"
#include "gaitdds/sensor_bridge/press_placement.hpp"
#include "gaitdds/sensor_bridge/uplink_checker.hpp"
#include "gaitdds/service/bundle_writer.hpp"
#include "gaitdds/service/latency_window.hpp"
#include "gaitdds/service/service_warnings.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::sensor_bridge {

// Counters of everything the bridge could not pass on as it came.
struct BridgeCounters {
  std::atomic<std::uint64_t> imu_frames{0};
  std::atomic<std::uint64_t> imu_published{0};
  std::atomic<std::uint64_t> unknown_device_frames{0};
  std::atomic<std::uint64_t> duplicate_samples{0};  // dropped: already passed on
  std::atomic<std::uint64_t> sequence_gaps{0};
  std::atomic<std::uint64_t> missing_samples{0};
  std::atomic<std::uint64_t> time_backwards{0};
  std::atomic<std::uint64_t> invalid_values{0};  // MCU said read error, or a bad button mode
  std::atomic<std::uint64_t> saturated_samples{0};
  std::atomic<std::uint64_t> downlink_valid{0};
  std::atomic<std::uint64_t> downlink_invalid{0};
  std::atomic<std::uint64_t> downlink_write_failures{0};
  std::atomic<std::uint64_t> histories_sent{0};  // answers on gait/imu_history
};

// The bridge between the prosthesis MCU and DDS: frames from the link →
// gait/imu, gait/contact, gait/mode_label; gait/phase + gait/mode → one
// downlink frame per sample, or "invalid" when they are late, stale, not
// valid, or their publisher is gone.
class SensorBridge {
 public:
  SensorBridge(BridgeConfig config, std::unique_ptr<mcu_link::ByteLink> link);
  ~SensorBridge();
  SensorBridge(const SensorBridge&) = delete;
  SensorBridge& operator=(const SensorBridge&) = delete;

  // Reads the link on the calling thread until `stop` is requested.
  void run(service::ShutdownSignal& stop);
  [[nodiscard]] service::StatusSnapshot snapshot();
  [[nodiscard]] const BridgeCounters& counters() const { return counters_; }

 private:
  struct Device {
    const DeviceConfig* config = nullptr;
    UplinkChecker uplink;
    DownlinkGate gate;
    core::online::SampleRateMonitor rate;
    PressPlacement presses;
  };

  static std::map<std::uint8_t, Device> make_devices(const BridgeConfig& config);
  // Every answer names its device by id: a hash lookup, not a walk through
  // all the devices (which, at 256 devices, took a fifth of the bridge's time).
  static std::unordered_map<std::string, Device*> index_by_id(std::map<std::uint8_t, Device>& devices);
  void on_message(const mcu_link::Message& message);
  // One read of the link, fed to the decoder; the bytes it read.
  std::size_t read_link(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
  void handle(const mcu_link::ImuSampleMessage& m);
  void handle(const mcu_link::FootForceMessage& m);
  void handle(const mcu_link::ModeButtonMessage& m);
  void handle(const mcu_link::EstimateMessage& m);
  void on_history_request(const msg::ImuHistoryRequest& request);
  void on_phase(const msg::GaitPhaseEstimate& estimate, const service::fdds::SampleInfo& info);
  void on_mode(const msg::ModeEstimate& estimate, const service::fdds::SampleInfo& info);
  // Under mutex_: a rate-limited warning naming the checks an estimate failed.
  void warn_if_implausible(const std::optional<mcu_link::EstimateMessage>& frame);
  void report_rate(const Device& device, std::uint32_t seq, bool rate_ok);
  enum class EstimateTopic { Phase, Mode };
  static const char* topic_name(EstimateTopic topic);
  EstimateWriters& writers_of(EstimateTopic topic) {
    return topic == EstimateTopic::Phase ? phase_writers_ : mode_writers_;
  }
  // Under mutex_: whether a sample from `info`'s writer may reach the gate.
  bool from_followed_writer(EstimateTopic topic, const std::string& device_id, const service::fdds::SampleInfo& info);
  void on_writer_change(EstimateTopic topic, const service::WriterChange& change);
  template <typename Estimate>
  using OnEstimate = void (SensorBridge::*)(const Estimate&, const service::fdds::SampleInfo&);
  // With batch_topics: a reader of gait/phase_batch or gait/mode_batch that
  // hands each answer of a batch to `on_estimate`, as if it had come alone.
  template <typename Batch, typename Reader, typename Estimate>
  std::unique_ptr<Reader> batch_reader(const char* topic, EstimateTopic estimate_topic,
                                       OnEstimate<Estimate> on_estimate);
  // Under mutex_: both followed writers of the device alive / a second writer of either alive.
  [[nodiscard]] bool followed_alive(const std::string& device_id) const;
  [[nodiscard]] bool intruded(const std::string& device_id) const;
  // Under mutex_: each gate told whether its device's publishers are trusted.
  void update_publisher_state();
  void watchdog_loop();
  void send(const std::optional<mcu_link::EstimateMessage>& message);
  Device* device_by_index(std::uint8_t index);
  Device* device_by_id(const std::string& id);
  void count_and_report(const Device& device, std::uint32_t seq, const CheckedImuSample& sample);

  BridgeConfig config_;
  std::unique_ptr<mcu_link::ByteLink> link_;
  mcu_link::FrameDecoder decoder_;
  // What read_link last saw of the link, to report changes once.
  bool link_was_up_ = false;
  std::uint64_t foreign_before_ = 0;
  std::uint64_t rejected_before_ = 0;
  std::mutex downlink_mutex_;  // encoder_ and writing to link_
  mcu_link::FrameEncoder encoder_;
  BridgeCounters counters_;
  service::LatencyWindow round_trip_;

  std::mutex mutex_;  // devices_ (gates), liveliness, warnings_
  std::map<std::uint8_t, Device> devices_;
  std::unordered_map<std::string, Device*> devices_by_id_;  // into devices_, which never changes after construction
  EstimateWriters phase_writers_;
  EstimateWriters mode_writers_;
  service::ServiceWarnings warnings_;
  service::RateLimitedLog decode_log_, sequence_log_, device_log_, value_log_, check_log_, rate_log_, intruder_log_,
      foreign_log_, history_log_;

  service::DdsSession session_;
  ImuPublisher imu_;
  service::TypedWriter<msg::ContactSample, msg::ContactSamplePubSubType> contact_writer_;
  service::ContactBundleWriter contact_bundle_writer_;
  service::TypedWriter<msg::ModeLabel, msg::ModeLabelPubSubType> label_writer_;
  service::TypedReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase_reader_;
  service::TypedReader<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode_reader_;
  // With batch_topics only: the answers to gait/imu_batch.
  using PhaseBatchReader = service::TypedReader<msg::GaitPhaseEstimateBatch, msg::GaitPhaseEstimateBatchPubSubType>;
  using ModeBatchReader = service::TypedReader<msg::ModeEstimateBatch, msg::ModeEstimateBatchPubSubType>;
  std::unique_ptr<PhaseBatchReader> phase_batch_reader_;
  std::unique_ptr<ModeBatchReader> mode_batch_reader_;
  // Without a history (imu_history_s: 0) neither exists: requests go unanswered.
  std::unique_ptr<ImuHistoryStore> history_;
  using HistoryWriter = service::TypedWriter<msg::ImuHistory, msg::ImuHistoryPubSubType>;
  using HistoryRequestReader = service::TypedReader<msg::ImuHistoryRequest, msg::ImuHistoryRequestPubSubType>;
  std::unique_ptr<HistoryWriter> history_writer_;
  std::unique_ptr<HistoryRequestReader> history_request_reader_;
  std::atomic<bool> stopping_{false};
  std::thread watchdog_;
  service::StatusReporter status_;
};

// The link the configuration asks for. Throws mcu_link::LinkError.
[[nodiscard]] std::unique_ptr<mcu_link::ByteLink> open_link(const BridgeConfig& config);

}  // namespace gaitdds::sensor_bridge
