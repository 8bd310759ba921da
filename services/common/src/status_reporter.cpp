#include "gaitdds/service/status_reporter.hpp"

#include <spdlog/spdlog.h>

#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/topic_names.hpp"

namespace gaitdds::service {
namespace {

const char* state_name(msg::ServiceState state) {
  switch (state) {
    case msg::SERVICE_STATE_UNKNOWN:
      return "unknown";
    case msg::SERVICE_STARTING:
      return "starting";
    case msg::SERVICE_RUNNING:
      return "running";
    case msg::SERVICE_DEGRADED:
      return "degraded";
    case msg::SERVICE_FAULT:
      return "fault";
    case msg::SERVICE_STOPPING:
      return "stopping";
  }
  return "?";
}

std::string truncated(const std::string& text, std::size_t max_length) {
  return text.size() <= max_length ? text : text.substr(0, max_length);
}

}  // namespace

StatusReporter::StatusReporter(DdsSession& session, std::string service_name, std::string model_id, SnapshotFn snapshot,
                               std::chrono::milliseconds period, std::chrono::milliseconds log_every)
    : writer_(session, topics::kStatus, profiles::kLatchedWriter),
      service_name_(std::move(service_name)),
      host_name_(truncated(host_name(), 64)),
      model_id_(truncated(std::move(model_id), 64)),
      snapshot_(std::move(snapshot)),
      period_(period),
      log_every_(log_every),
      started_(std::chrono::steady_clock::now()),
      thread_([this] { run(); }) {}

StatusReporter::~StatusReporter() { stop(); }

void StatusReporter::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) {
      return;
    }
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  StatusSnapshot last = snapshot_();
  last.state = msg::SERVICE_STOPPING;
  publish(last);
}

void StatusReporter::run() {
  auto next_log = std::chrono::steady_clock::now() + log_every_;
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, period_, [this] { return stopping_; })) {
    lock.unlock();
    const StatusSnapshot snapshot = snapshot_();
    publish(snapshot);
    if (std::chrono::steady_clock::now() >= next_log) {
      next_log += log_every_;
      spdlog::info(
          "status: {}, in {}, out {}, rejected {}, gaps {}, deadline misses {}, latency median {:.0f} µs "
          "max {:.0f} µs{}{}",
          state_name(snapshot.state), snapshot.samples_in, snapshot.samples_out, snapshot.samples_rejected,
          snapshot.sequence_gaps, snapshot.deadline_misses, snapshot.latency_median_us, snapshot.latency_max_us,
          snapshot.message.empty() ? "" : "; ", snapshot.message);
    }
    lock.lock();
  }
}

void StatusReporter::set_model_id(const std::string& model_id) {
  const std::lock_guard lock(model_id_mutex_);
  model_id_ = truncated(model_id, 64);
}

void StatusReporter::publish(const StatusSnapshot& snapshot) {
  msg::ServiceStatus status;
  status.service_name(truncated(service_name_, 32));
  status.host_name(host_name_);
  status.state(snapshot.state);
  status.host_time_ns(realtime_ns());
  status.uptime_ms(static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started_).count()));
  status.samples_in(snapshot.samples_in);
  status.samples_out(snapshot.samples_out);
  status.samples_rejected(snapshot.samples_rejected);
  status.sequence_gaps(snapshot.sequence_gaps);
  status.deadline_misses(snapshot.deadline_misses);
  status.latency_median_us(snapshot.latency_median_us);
  status.latency_max_us(snapshot.latency_max_us);
  {
    const std::lock_guard lock(model_id_mutex_);
    status.model_id(model_id_);
  }
  status.message(truncated(snapshot.message, 160));
  status.refused_by_reason(snapshot.refused_by_reason);
  writer_.write(status);
}

}  // namespace gaitdds::service
