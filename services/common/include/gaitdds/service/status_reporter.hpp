#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::service {

// A service's view of itself at one moment; the reporter adds identity and time.
struct StatusSnapshot {
  msg::ServiceState state = msg::SERVICE_RUNNING;
  std::uint64_t samples_in = 0;
  std::uint64_t samples_out = 0;
  std::uint64_t samples_rejected = 0;
  std::uint64_t sequence_gaps = 0;
  std::uint64_t deadline_misses = 0;
  double latency_median_us = 0.0;
  double latency_max_us = 0.0;
  std::string message;
  std::array<std::uint64_t, 16> refused_by_reason{};  // index i: reason bit 1 << i
};

// Publishes gait/status (transient-local) once per period from a snapshot
// the service provides, on its own thread, and logs it every log_every.
class StatusReporter {
 public:
  using SnapshotFn = std::function<StatusSnapshot()>;

  StatusReporter(DdsSession& session, std::string service_name, std::string model_id, SnapshotFn snapshot,
                 std::chrono::milliseconds period = std::chrono::milliseconds(1000),
                 std::chrono::milliseconds log_every = std::chrono::milliseconds(10000));
  ~StatusReporter();
  StatusReporter(const StatusReporter&) = delete;
  StatusReporter& operator=(const StatusReporter&) = delete;

  // Publishes a final STOPPING status and stops the thread.
  void stop();
  // The model now answering (after a reload).
  void set_model_id(const std::string& model_id);

 private:
  void run();
  void publish(const StatusSnapshot& snapshot);

  TypedWriter<msg::ServiceStatus, msg::ServiceStatusPubSubType> writer_;
  std::string service_name_;
  std::string host_name_;
  std::mutex model_id_mutex_;
  std::string model_id_;  // guarded by model_id_mutex_
  SnapshotFn snapshot_;
  std::chrono::milliseconds period_;
  std::chrono::milliseconds log_every_;
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace gaitdds::service
