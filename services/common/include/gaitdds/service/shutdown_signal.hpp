#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace gaitdds::service {

// SIGINT/SIGTERM as an ordinary event. Construct it first thing in main():
// it blocks both signals in the calling thread, so every thread started
// afterwards (Fast DDS's included) inherits the mask, and one thread waits
// for them with sigwait(). Nothing runs in signal-handler context.
class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // True once a stop was requested; waits at most `timeout` for it.
  bool wait_for(std::chrono::milliseconds timeout);
  [[nodiscard]] bool requested();
  // The signal that arrived (0 if the stop came from request()).
  [[nodiscard]] int signal_number();
  void request(int signal_number = 0);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool requested_ = false;
  int signal_number_ = 0;
  std::atomic<bool> waiter_done_{false};
  std::thread waiter_;
};

}  // namespace gaitdds::service
