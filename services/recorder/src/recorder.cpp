#include "gaitdds/recorder/recorder.hpp"

#include <spdlog/spdlog.h>
#include <gaitdds/msg/gaitdds_idl.hpp>

#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::recorder {

std::vector<TopicChannel> recorded_topics() { return service::every_topic(); }

Recorder::Recorder(const RecorderConfig& config)
    : config_(config),
      session_(service::named_participant(config.common.dds, "recorder")),
      files_(config.files, recorded_topics(), msg::kIdlText) {
  const service::TapProfiles profiles{service::profiles::kRecorderReader, service::profiles::kRecorderLatchedReader,
                                      service::profiles::kRecorderBatchReader};
  // A sample that came in a bundle is logged as if it had come alone: as
  // much earlier than its bundle as it is older than the bundle's newest.
  subscriptions_ = std::make_unique<service::EveryTopicTap>(
      session_, profiles, config.streams, [this](const service::fdds::SampleInfo& info, service::TappedSample sample) {
        files_.write(sample.channel, info.sample_identity.sequence_number().low,
                     static_cast<std::uint64_t>(service::realtime_ns() - sample.older_than_message_ns),
                     static_cast<std::uint64_t>(info.source_timestamp.to_ns() - sample.older_than_message_ns),
                     std::move(sample.cdr));
        write_latency_.add(static_cast<double>(service::monotonic_ns() - sample.taken_monotonic_ns) / 1000.0);
      });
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
