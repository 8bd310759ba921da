#include "gaitdds/service/topic_tap.hpp"

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <atomic>

#include "gaitdds/service/cdr_codec.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"

namespace gaitdds::service {

// Named rather than anonymous: EveryTopicTap::Readers holds these types, and
// in the unity build an anonymous namespace would give them internal linkage.
namespace tap_detail {

// Index of each topic in every_topic().
enum Channel : std::size_t { kImu, kContact, kModeLabel, kPhase, kMode, kCalibration, kStatus };

// One topic into the sink, each sample re-serialised to its CDR.
template <typename T, typename PubSubType>
class TopicReader {
 public:
  TopicReader(DdsSession& session, const TapSink& sink, const TapDemand& demand, std::size_t channel,
              const std::string& profile)
      : reader_(session, every_topic()[channel].topic, profile,
                ReaderCallbacks<T>{[&sink, &demand, channel](const T& sample, const fdds::SampleInfo& info) {
                                     if (demand && !demand(channel)) {
                                       return;
                                     }
                                     const std::int64_t taken_ns = monotonic_ns();
                                     sink(info, TappedSample{channel, taken_ns, to_cdr<PubSubType>(sample)});
                                   },
                                   {},
                                   {}}) {}

  [[nodiscard]] std::uint64_t received() const { return reader_.counters().received; }
  [[nodiscard]] std::uint64_t lost() const { return reader_.counters().samples_lost; }

 private:
  TypedReader<T, PubSubType> reader_;
};

// One batch topic into the sink: each of its samples on `channel`, as if it
// had come alone on that channel's topic.
template <typename Batch, typename BatchPubSubType, typename PubSubType>
class BatchTopicReader {
 public:
  BatchTopicReader(DdsSession& session, const TapSink& sink, const TapDemand& demand, const char* topic,
                   std::size_t channel, const std::string& profile)
      : reader_(
            session, topic, profile,
            ReaderCallbacks<Batch>{[this, &sink, &demand, channel](const Batch& batch, const fdds::SampleInfo& info) {
                                     const auto& samples = elements(batch);
                                     received_ += samples.size();
                                     if (demand && !demand(channel)) {
                                       return;
                                     }
                                     for (const auto& sample : samples) {
                                       sink(info, TappedSample{channel, monotonic_ns(), to_cdr<PubSubType>(sample)});
                                     }
                                   },
                                   {},
                                   {}}) {}

  [[nodiscard]] std::uint64_t received() const { return received_; }
  [[nodiscard]] std::uint64_t lost() const { return reader_.counters().samples_lost; }

 private:
  static const auto& elements(const msg::ImuSampleBatch& batch) { return batch.samples(); }
  static const auto& elements(const msg::GaitPhaseEstimateBatch& batch) { return batch.estimates(); }
  static const auto& elements(const msg::ModeEstimateBatch& batch) { return batch.estimates(); }

  std::atomic<std::uint64_t> received_{0};
  TypedReader<Batch, BatchPubSubType> reader_;
};

}  // namespace tap_detail

using namespace tap_detail;

std::vector<TopicType> every_topic() {
  return {{topics::kImu, "gaitdds::msg::ImuSample"},
          {topics::kContact, "gaitdds::msg::ContactSample"},
          {topics::kModeLabel, "gaitdds::msg::ModeLabel"},
          {topics::kPhase, "gaitdds::msg::GaitPhaseEstimate"},
          {topics::kMode, "gaitdds::msg::ModeEstimate"},
          {topics::kCalibration, "gaitdds::msg::Calibration", true},
          {topics::kStatus, "gaitdds::msg::ServiceStatus", true}};
}

struct EveryTopicTap::Readers {
  Readers(DdsSession& session, const TapProfiles& profiles, TapSink tap_sink, TapDemand tap_demand)
      : sink(std::move(tap_sink)),
        demand(std::move(tap_demand)),
        imu(session, sink, demand, kImu, profiles.stream),
        contact(session, sink, demand, kContact, profiles.stream),
        mode_label(session, sink, demand, kModeLabel, profiles.stream),
        phase(session, sink, demand, kPhase, profiles.stream),
        mode(session, sink, demand, kMode, profiles.stream),
        calibration(session, sink, demand, kCalibration, profiles.latched),
        status(session, sink, demand, kStatus, profiles.latched),
        imu_batch(session, sink, demand, topics::kImuBatch, kImu, profiles.batch),
        phase_batch(session, sink, demand, topics::kPhaseBatch, kPhase, profiles.batch),
        mode_batch(session, sink, demand, topics::kModeBatch, kMode, profiles.batch) {}

  // Sum of one counter over all ten readers.
  template <typename Counter>
  [[nodiscard]] std::uint64_t total(Counter counter) const {
    return counter(imu) + counter(contact) + counter(mode_label) + counter(phase) + counter(mode) +
           counter(calibration) + counter(status) + counter(imu_batch) + counter(phase_batch) + counter(mode_batch);
  }

  TapSink sink;  // first: the readers call them until they are destroyed
  TapDemand demand;
  TopicReader<msg::ImuSample, msg::ImuSamplePubSubType> imu;
  TopicReader<msg::ContactSample, msg::ContactSamplePubSubType> contact;
  TopicReader<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label;
  TopicReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase;
  TopicReader<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode;
  TopicReader<msg::Calibration, msg::CalibrationPubSubType> calibration;
  TopicReader<msg::ServiceStatus, msg::ServiceStatusPubSubType> status;
  BatchTopicReader<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType, msg::ImuSamplePubSubType> imu_batch;
  BatchTopicReader<msg::GaitPhaseEstimateBatch, msg::GaitPhaseEstimateBatchPubSubType, msg::GaitPhaseEstimatePubSubType>
      phase_batch;
  BatchTopicReader<msg::ModeEstimateBatch, msg::ModeEstimateBatchPubSubType, msg::ModeEstimatePubSubType> mode_batch;
};

EveryTopicTap::EveryTopicTap(DdsSession& session, const TapProfiles& profiles, TapSink sink, TapDemand demand)
    : readers_(std::make_unique<Readers>(session, profiles, std::move(sink), std::move(demand))) {}

EveryTopicTap::~EveryTopicTap() = default;

std::uint64_t EveryTopicTap::received() const {
  return readers_->total([](const auto& r) { return r.received(); });
}

std::uint64_t EveryTopicTap::lost() const {
  return readers_->total([](const auto& r) { return r.lost(); });
}

}  // namespace gaitdds::service
