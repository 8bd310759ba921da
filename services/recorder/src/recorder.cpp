#include "gaitdds/recorder/recorder.hpp"

#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <spdlog/spdlog.h>
#include <gaitdds/msg/gaitdds_idl.hpp>

#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"

namespace gaitdds::recorder {

namespace {

using service::ReaderCallbacks;
using service::TypedReader;

// Index of each topic in recorded_topics(), which is also its MCAP channel id − 1.
enum Channel : std::size_t { kImu, kContact, kModeLabel, kPhase, kMode, kCalibration, kStatus };

// One topic into the files: each sample re-serialised to the CDR it travelled as.
template <typename T, typename PubSubType>
class TopicRecorder {
 public:
  TopicRecorder(service::DdsSession& session, RecordingFiles& files, service::LatencyWindow& latency,
                std::size_t channel, const std::string& topic, const char* profile)
      : reader_(session, topic, profile,
                ReaderCallbacks<T>{[&files, &latency, channel](const T& sample, const service::fdds::SampleInfo& info) {
                                     const std::int64_t received_ns = service::monotonic_ns();
                                     files.write(channel, info.sample_identity.sequence_number().low,
                                                 static_cast<std::uint64_t>(service::realtime_ns()),
                                                 static_cast<std::uint64_t>(info.source_timestamp.to_ns()),
                                                 service::to_cdr<PubSubType>(sample));
                                     latency.add(static_cast<double>(service::monotonic_ns() - received_ns) / 1000.0);
                                   },
                                   {},
                                   {}}) {}

  [[nodiscard]] std::uint64_t received() const { return reader_.counters().received; }
  [[nodiscard]] std::uint64_t lost() const { return reader_.counters().samples_lost; }

 private:
  TypedReader<T, PubSubType> reader_;
};

}  // namespace

std::vector<TopicChannel> recorded_topics() {
  namespace t = service::topics;
  return {{t::kImu, "gaitdds::msg::ImuSample"},       {t::kContact, "gaitdds::msg::ContactSample"},
          {t::kModeLabel, "gaitdds::msg::ModeLabel"}, {t::kPhase, "gaitdds::msg::GaitPhaseEstimate"},
          {t::kMode, "gaitdds::msg::ModeEstimate"},   {t::kCalibration, "gaitdds::msg::Calibration"},
          {t::kStatus, "gaitdds::msg::ServiceStatus"}};
}

struct Recorder::Subscriptions {
  Subscriptions(service::DdsSession& session, RecordingFiles& files, service::LatencyWindow& latency)
      : imu(session, files, latency, kImu, service::topics::kImu, service::profiles::kRecorderReader),
        contact(session, files, latency, kContact, service::topics::kContact, service::profiles::kRecorderReader),
        mode_label(session, files, latency, kModeLabel, service::topics::kModeLabel,
                   service::profiles::kRecorderReader),
        phase(session, files, latency, kPhase, service::topics::kPhase, service::profiles::kRecorderReader),
        mode(session, files, latency, kMode, service::topics::kMode, service::profiles::kRecorderReader),
        calibration(session, files, latency, kCalibration, service::topics::kCalibration,
                    service::profiles::kRecorderLatchedReader),
        status(session, files, latency, kStatus, service::topics::kStatus, service::profiles::kRecorderLatchedReader) {}

  // Sum of one counter over all seven readers.
  template <typename Counter>
  [[nodiscard]] std::uint64_t total(Counter counter) const {
    return counter(imu) + counter(contact) + counter(mode_label) + counter(phase) + counter(mode) +
           counter(calibration) + counter(status);
  }
  [[nodiscard]] std::uint64_t received() const {
    return total([](const auto& r) { return r.received(); });
  }
  [[nodiscard]] std::uint64_t lost() const {
    return total([](const auto& r) { return r.lost(); });
  }

  TopicRecorder<msg::ImuSample, msg::ImuSamplePubSubType> imu;
  TopicRecorder<msg::ContactSample, msg::ContactSamplePubSubType> contact;
  TopicRecorder<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label;
  TopicRecorder<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase;
  TopicRecorder<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode;
  TopicRecorder<msg::Calibration, msg::CalibrationPubSubType> calibration;
  TopicRecorder<msg::ServiceStatus, msg::ServiceStatusPubSubType> status;
};

Recorder::Recorder(const RecorderConfig& config)
    : config_(config),
      session_(service::named_participant(config.common.dds, "recorder")),
      files_(config.files, recorded_topics(), msg::kIdlText) {
  subscriptions_ = std::make_unique<Subscriptions>(session_, files_, write_latency_);
}

Recorder::~Recorder() {
  subscriptions_.reset();  // no callback may write after the files close
  files_.close();
}

void Recorder::run(service::ShutdownSignal& shutdown) {
  service::StatusReporter status(
      session_, "recorder", "",
      [this] {
        const RecordingStats s = files_.stats();
        service::StatusSnapshot snapshot;
        snapshot.state = s.writing ? msg::SERVICE_RUNNING : msg::SERVICE_FAULT;
        snapshot.samples_in = subscriptions_->received();
        snapshot.samples_out = s.messages_written;
        snapshot.samples_rejected = s.messages_dropped;
        snapshot.sequence_gaps = subscriptions_->lost();
        const service::LatencySummary latency = write_latency_.take();
        snapshot.latency_median_us = latency.median_us;
        snapshot.latency_max_us = latency.max_us;
        snapshot.message = s.writing ? s.current_file : s.last_error;
        return snapshot;
      },
      config_.common.status_period);
  while (!shutdown.wait_for(config_.files.flush_period)) {
    files_.tick();
  }
  status.stop();
  subscriptions_.reset();
  files_.close();
  const RecordingStats s = files_.stats();
  spdlog::info("stopped: {} messages written, {} dropped, {} files closed", s.messages_written, s.messages_dropped,
               s.files_closed);
}

}  // namespace gaitdds::recorder
