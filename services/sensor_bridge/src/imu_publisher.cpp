#include "gaitdds/sensor_bridge/imu_publisher.hpp"

#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::sensor_bridge {

namespace topics = service::topics;
namespace profiles = service::profiles;

ImuPublisher::ImuPublisher(service::DdsSession& session, bool batch_topics, Published on_published)
    : bundle_writer_(session, topics::kImuBundle), on_published_(std::move(on_published)) {
  if (batch_topics) {
    batch_writer_ = std::make_unique<BatchWriter>(session, topics::kImuBatch, profiles::kImuBatchWriter);
    pending_.samples().reserve(msg::SAMPLE_BATCH_MAX_SAMPLES);
  } else {
    sample_writer_ = std::make_unique<SampleWriter>(session, topics::kImu, profiles::kImuWriter);
  }
}

void ImuPublisher::publish(const msg::ImuSample& sample) {
  if (!batching()) {
    if (sample_writer_->write(sample)) {
      bundle_writer_.add(sample);
      on_published_(sample);
    }
    return;
  }
  pending_.samples().push_back(sample);
  if (pending_.samples().size() >= msg::SAMPLE_BATCH_MAX_SAMPLES) {
    flush();
  }
}

void ImuPublisher::flush() {
  if (!has_pending()) {
    return;
  }
  if (batch_writer_->write(pending_)) {
    for (const msg::ImuSample& sample : pending_.samples()) {
      bundle_writer_.add(sample);
      on_published_(sample);
    }
  }
  pending_.samples().clear();
}

}  // namespace gaitdds::sensor_bridge
