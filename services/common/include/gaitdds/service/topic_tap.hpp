#pragma once

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::service {

// One gaitdds topic and the IDL type of its samples.
struct TopicType {
  std::string topic;
  std::string type_name;  // e.g. "gaitdds::msg::ImuSample"
  bool latched = false;   // transient-local: the newest value is what matters (calibration, status)
};

// Every gaitdds topic, in the order EveryTopicTap numbers them (channel 0 first).
[[nodiscard]] std::vector<TopicType> every_topic();

// Which QoS profiles a tap reads with: one for the streams (imu, contact,
// mode labels, estimates), one for the latched topics (calibration, status),
// one for the batch topics (gait/imu_batch, gait/phase_batch, gait/mode_batch).
struct TapProfiles {
  std::string stream;
  std::string latched;
  std::string batch;
};

// Where a tap takes the per-sample streams (gait/imu, gait/contact, gait/phase, gait/mode) from.
enum class StreamSource {
  kSamples,  // as the control path gets them: each sample alone, or in the bridge's batches
  kBundles,  // from their bundle topics, ~50 ms late, at a tenth of a message per sample (docs/topics.md#bundles)
};

// One sample of any topic, re-serialised to the CDR bytes it travelled as
// (with the encapsulation header).
struct TappedSample {
  std::size_t channel = 0;              // index in every_topic()
  std::int64_t taken_monotonic_ns = 0;  // when the reader handed it over, before serialising
  // For a sample that came in a batch or a bundle: how much earlier than
  // the newest sample in it its writer's host stamped it (0 if it came alone).
  std::int64_t older_than_message_ns = 0;
  std::vector<std::uint8_t> cdr;
};
// Runs on the readers' listener threads, so it must not block.
using TapSink = std::function<void(const fdds::SampleInfo& info, TappedSample sample)>;
// Whether anybody wants the samples of a channel now; those nobody wants are
// taken from DDS and not serialised. Must be cheap and thread-safe.
using TapDemand = std::function<bool(std::size_t channel)>;

// Readers on every gaitdds topic that hand each sample to one sink: what the
// recorder writes to files and the live view serves to its clients. A
// batch's or a bundle's samples reach the sink one by one on their own
// topic's channel (gait/imu_batch and gait/imu_bundle as gait/imu, ...), so
// that recordings and clients see the same topics however they travelled.
class EveryTopicTap {
 public:
  // Without a demand function every sample goes to the sink. With bundles,
  // `profiles.batch` reads the bundle topics.
  EveryTopicTap(DdsSession& session, const TapProfiles& profiles, StreamSource streams, TapSink sink,
                TapDemand demand = {});
  ~EveryTopicTap();
  EveryTopicTap(const EveryTopicTap&) = delete;
  EveryTopicTap& operator=(const EveryTopicTap&) = delete;

  [[nodiscard]] std::uint64_t received() const;  // samples, all topics together, those in batches too
  [[nodiscard]] std::uint64_t lost() const;      // samples (or whole batches) DDS reported lost, all topics together

 private:
  struct Readers;
  std::unique_ptr<Readers> readers_;
};

}  // namespace gaitdds::service
