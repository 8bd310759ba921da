#include "gaitdds/service/topic_tap.hpp"

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>

#include "gaitdds/service/batch_elements.hpp"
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
                                     sink(info, TappedSample{channel, taken_ns, 0, to_cdr<PubSubType>(sample)});
                                   },
                                   {},
                                   {}}) {}

  [[nodiscard]] std::uint64_t received() const { return reader_.counters().received; }
  [[nodiscard]] std::uint64_t lost() const { return reader_.counters().samples_lost; }

 private:
  TypedReader<T, PubSubType> reader_;
};

// One batch or bundle topic into the sink: each of its samples on
// `channel`, as if it had come alone on that channel's topic.
template <typename Batch, typename BatchPubSubType, typename PubSubType>
class BatchTopicReader {
 public:
  BatchTopicReader(DdsSession& session, const TapSink& sink, const TapDemand& demand, const char* topic,
                   std::size_t channel, const std::string& profile)
      : reader_(session, topic, profile,
                ReaderCallbacks<Batch>{
                    [this, &sink, &demand, channel](const Batch& batch, const fdds::SampleInfo& info) {
                      const auto& samples = batch_elements(batch);
                      received_ += samples.size();
                      if (demand && !demand(channel)) {
                        return;
                      }
                      const std::int64_t newest_ns = newest_host_time_ns(samples);
                      for (const auto& sample : samples) {
                        sink(info, TappedSample{channel, monotonic_ns(), older_than_newest_ns(sample, newest_ns),
                                                to_cdr<PubSubType>(sample)});
                      }
                    },
                    {},
                    {}}) {}

  [[nodiscard]] std::uint64_t received() const { return received_; }
  [[nodiscard]] std::uint64_t lost() const { return reader_.counters().samples_lost; }

 private:
  template <typename Samples>
  static std::int64_t newest_host_time_ns(const Samples& samples) {
    std::int64_t newest_ns = std::numeric_limits<std::int64_t>::min();
    for (const auto& sample : samples) {
      newest_ns = std::max(newest_ns, outgoing_host_time_ns(sample));
    }
    return newest_ns;
  }
  // Within [0, 1 s]: a bundle spans 50 ms, and a step of the writer's wall
  // clock between two of its samples must not move a log time far.
  template <typename Sample>
  static std::int64_t older_than_newest_ns(const Sample& sample, std::int64_t newest_ns) {
    return std::clamp<std::int64_t>(newest_ns - outgoing_host_time_ns(sample), 0, 1'000'000'000);
  }

  std::atomic<std::uint64_t> received_{0};
  TypedReader<Batch, BatchPubSubType> reader_;
};

using ImuBatchReader = BatchTopicReader<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType, msg::ImuSamplePubSubType>;
using ContactBatchReader =
    BatchTopicReader<msg::ContactSampleBatch, msg::ContactSampleBatchPubSubType, msg::ContactSamplePubSubType>;
using PhaseBatchReader = BatchTopicReader<msg::GaitPhaseEstimateBatch, msg::GaitPhaseEstimateBatchPubSubType,
                                          msg::GaitPhaseEstimatePubSubType>;
using ModeBatchReader =
    BatchTopicReader<msg::ModeEstimateBatch, msg::ModeEstimateBatchPubSubType, msg::ModeEstimatePubSubType>;

// gait/imu, gait/contact, gait/phase and gait/mode as their writers send
// them to everybody else: alone or in batches.
struct StreamsAsSent {
  StreamsAsSent(DdsSession& session, const TapSink& sink, const TapDemand& demand, const TapProfiles& profiles)
      : imu(session, sink, demand, kImu, profiles.stream),
        contact(session, sink, demand, kContact, profiles.stream),
        phase(session, sink, demand, kPhase, profiles.stream),
        mode(session, sink, demand, kMode, profiles.stream),
        imu_batch(session, sink, demand, topics::kImuBatch, kImu, profiles.batch),
        phase_batch(session, sink, demand, topics::kPhaseBatch, kPhase, profiles.batch),
        mode_batch(session, sink, demand, topics::kModeBatch, kMode, profiles.batch) {}

  template <typename Counter>
  [[nodiscard]] std::uint64_t total(Counter counter) const {
    return counter(imu) + counter(contact) + counter(phase) + counter(mode) + counter(imu_batch) +
           counter(phase_batch) + counter(mode_batch);
  }

  TopicReader<msg::ImuSample, msg::ImuSamplePubSubType> imu;
  TopicReader<msg::ContactSample, msg::ContactSamplePubSubType> contact;
  TopicReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase;
  TopicReader<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode;
  ImuBatchReader imu_batch;
  PhaseBatchReader phase_batch;
  ModeBatchReader mode_batch;
};

// The same four streams from their bundle topics.
struct StreamsInBundles {
  StreamsInBundles(DdsSession& session, const TapSink& sink, const TapDemand& demand, const TapProfiles& profiles)
      : imu(session, sink, demand, topics::kImuBundle, kImu, profiles.batch),
        contact(session, sink, demand, topics::kContactBundle, kContact, profiles.batch),
        phase(session, sink, demand, topics::kPhaseBundle, kPhase, profiles.batch),
        mode(session, sink, demand, topics::kModeBundle, kMode, profiles.batch) {}

  template <typename Counter>
  [[nodiscard]] std::uint64_t total(Counter counter) const {
    return counter(imu) + counter(contact) + counter(phase) + counter(mode);
  }

  ImuBatchReader imu;
  ContactBatchReader contact;
  PhaseBatchReader phase;
  ModeBatchReader mode;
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
  Readers(DdsSession& session, const TapProfiles& profiles, StreamSource streams, TapSink tap_sink,
          TapDemand tap_demand)
      : sink(std::move(tap_sink)),
        demand(std::move(tap_demand)),
        mode_label(session, sink, demand, kModeLabel, profiles.stream),
        calibration(session, sink, demand, kCalibration, profiles.latched),
        status(session, sink, demand, kStatus, profiles.latched) {
    if (streams == StreamSource::kBundles) {
      in_bundles.emplace(session, sink, demand, profiles);
    } else {
      as_sent.emplace(session, sink, demand, profiles);
    }
  }
  // Sum of one counter over all readers.
  template <typename Counter>
  [[nodiscard]] std::uint64_t total(Counter counter) const {
    return counter(mode_label) + counter(calibration) + counter(status) + (as_sent ? as_sent->total(counter) : 0) +
           (in_bundles ? in_bundles->total(counter) : 0);
  }

  TapSink sink;  // first: the readers call them until they are destroyed
  TapDemand demand;
  TopicReader<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label;
  TopicReader<msg::Calibration, msg::CalibrationPubSubType> calibration;
  TopicReader<msg::ServiceStatus, msg::ServiceStatusPubSubType> status;
  std::optional<StreamsAsSent> as_sent;
  std::optional<StreamsInBundles> in_bundles;
};

EveryTopicTap::EveryTopicTap(DdsSession& session, const TapProfiles& profiles, StreamSource streams, TapSink sink,
                             TapDemand demand)
    : readers_(std::make_unique<Readers>(session, profiles, streams, std::move(sink), std::move(demand))) {}
EveryTopicTap::~EveryTopicTap() = default;

std::uint64_t EveryTopicTap::received() const {
  return readers_->total([](const auto& r) { return r.received(); });
}

std::uint64_t EveryTopicTap::lost() const {
  return readers_->total([](const auto& r) { return r.lost(); });
}

}  // namespace gaitdds::service
