#pragma once

#include <memory>

#include "gaitdds/live_view/foxglove_server.hpp"
#include "gaitdds/live_view/live_view_config.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/topic_tap.hpp"

namespace gaitdds::live_view {

// Every gaitdds topic → Foxglove WebSocket clients and the built-in page
// (docs/live-view.md). Subscribes only: it has no writer but its gait/status.
class LiveView {
 public:
  explicit LiveView(const LiveViewConfig& config);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  void run(service::ShutdownSignal& shutdown);

 private:
  LiveViewConfig config_;
  service::DdsSession session_;
  FoxgloveServer server_;
  std::unique_ptr<service::EveryTopicTap> tap_;
};

// The channels the live view advertises: every gaitdds topic, ids from 1.
[[nodiscard]] std::vector<foxglove::Channel> live_channels();

}  // namespace gaitdds::live_view
