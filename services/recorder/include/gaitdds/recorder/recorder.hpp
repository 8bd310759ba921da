#pragma once

#include <memory>
#include <vector>

#include "gaitdds/recorder/recorder_config.hpp"
#include "gaitdds/recorder/recording_files.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/latency_window.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/topic_tap.hpp"

namespace gaitdds::recorder {

// Every gaitdds topic → MCAP files (docs/recording-format.md#mcap). Runs
// until the shutdown signal, then closes the file properly.
class Recorder {
 public:
  explicit Recorder(const RecorderConfig& config);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void run(service::ShutdownSignal& shutdown);

 private:
  RecorderConfig config_;
  service::DdsSession session_;
  RecordingFiles files_;
  // Per sample: from the reader's callback to the sample handed to the file
  // (serialising to CDR and appending), as gait/status latency.
  service::LatencyWindow write_latency_;
  std::unique_ptr<service::EveryTopicTap> subscriptions_;
};

// The recorded topics, in channel order.
[[nodiscard]] std::vector<TopicChannel> recorded_topics();

}  // namespace gaitdds::recorder
