#include "gaitdds/live_view/live_view.hpp"

#include <spdlog/spdlog.h>
#include <gaitdds/msg/gaitdds_idl.hpp>

#include "gaitdds/live_view/web_files.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/status_reporter.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::live_view {

namespace {
// The channel of the topic every_topic()[index]: ids from 1.
std::uint32_t channel_id_of(std::size_t topic_index) { return static_cast<std::uint32_t>(topic_index + 1); }
}  // namespace

std::vector<foxglove::Channel> live_channels() {
  std::vector<foxglove::Channel> channels;
  for (const service::TopicType& topic : service::every_topic()) {
    channels.push_back({channel_id_of(channels.size()), topic.topic, topic.type_name, topic.latched});
  }
  return channels;
}

LiveView::LiveView(const LiveViewConfig& config)
    : config_(config),
      session_(service::named_participant(config.common.dds, "live_view")),
      server_(config.server, live_channels(), msg::kIdlText) {
  const std::string missing = config.server.web_dir.empty() ? "" : WebFiles(config.server.web_dir).missing_parts();
  if (!missing.empty()) {
    spdlog::warn("the built-in page is incomplete (missing {}): run scripts/install-deps.sh; Foxglove still connects",
                 missing);
  }
  const service::TapProfiles profiles{service::profiles::kLiveViewReader, service::profiles::kLatchedReader,
                                      service::profiles::kLiveViewBatchReader};
  tap_ = std::make_unique<service::EveryTopicTap>(
      session_, profiles, service::StreamSource::kSamples,
      [this](const service::fdds::SampleInfo&, service::TappedSample sample) {
        server_.publish(channel_id_of(sample.channel), static_cast<std::uint64_t>(service::realtime_ns()),
                        sample.taken_monotonic_ns, std::move(sample.cdr));
      },
      [this](std::size_t channel) { return server_.wanted(channel_id_of(channel)); });
  spdlog::info("serving the page at http://{}:{}/ and Foxglove at ws://{}:{} ({})", config.server.bind_address,
               server_.port(), config.server.bind_address, server_.port(),
               config.server.token.empty() ? "no token" : "token required");
}

LiveView::~LiveView() {
  tap_.reset();  // no callback may publish after the server stops
  server_.stop();
}

void LiveView::run(service::ShutdownSignal& shutdown) {
  service::StatusReporter status(
      session_, "live_view", "",
      [this] {
        const ServerStats s = server_.stats();
        service::StatusSnapshot snapshot;
        snapshot.samples_in = tap_->received();
        snapshot.samples_out = s.counters.sent;
        snapshot.samples_rejected = s.counters.dropped;
        snapshot.sequence_gaps = tap_->lost();
        const service::LatencySummary latency = server_.take_latency();
        snapshot.latency_median_us = latency.median_us;
        snapshot.latency_max_us = latency.max_us;
        snapshot.message = std::to_string(s.clients) + " clients on port " + std::to_string(server_.port()) + ", " +
                           std::to_string(s.counters.dropped) + " frames dropped, " +
                           std::to_string(s.counters.decimated) + " left out by max_rate_hz, " +
                           std::to_string(s.slow_disconnects) + " slow clients closed, " + std::to_string(s.refused) +
                           " refused";
        return snapshot;
      },
      config_.common.status_period);
  while (!shutdown.wait_for(std::chrono::milliseconds(200))) {
  }
  status.stop();
  tap_.reset();
  server_.stop();
  const ServerStats s = server_.stats();
  spdlog::info("stopped: {} frames sent, {} dropped, {} slow clients closed", s.counters.sent, s.counters.dropped,
               s.slow_disconnects);
}

}  // namespace gaitdds::live_view
