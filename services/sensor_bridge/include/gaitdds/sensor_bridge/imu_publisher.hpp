#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <cstdint>
#include <functional>
#include <memory>

#include "gaitdds/service/bundle_writer.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::sensor_bridge {

// gait/imu out of the bridge. One by one (the default), each sample is
// written as it comes. With batch_topics, samples are collected until the
// link has nothing more to read (the caller's flush()) or the batch is full,
// and written as one gait/imu_batch: under load one DDS message carries many
// devices' samples, and a lone sample still leaves at once. Either way every
// published sample goes into gait/imu_bundle too, for the recorder.
class ImuPublisher {
 public:
  // Called for every sample DDS accepted, in the order they were published.
  using Published = std::function<void(const msg::ImuSample&)>;

  ImuPublisher(service::DdsSession& session, bool batch_topics, Published on_published);

  void publish(const msg::ImuSample& sample);
  // Writes the samples collected so far (batching only; nothing to do otherwise).
  void flush();

  [[nodiscard]] bool batching() const { return batch_writer_ != nullptr; }
  [[nodiscard]] bool has_pending() const { return !pending_.samples().empty(); }
  // gait/imu_batch messages written (0 unless batching).
  [[nodiscard]] std::uint64_t batches_written() const {
    return batching() ? batch_writer_->counters().written.load() : 0;
  }

 private:
  using SampleWriter = service::TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType>;
  using BatchWriter = service::TypedWriter<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType>;
  std::unique_ptr<SampleWriter> sample_writer_;
  std::unique_ptr<BatchWriter> batch_writer_;
  msg::ImuSampleBatch pending_;
  service::ImuBundleWriter bundle_writer_;
  Published on_published_;
};

}  // namespace gaitdds::sensor_bridge
