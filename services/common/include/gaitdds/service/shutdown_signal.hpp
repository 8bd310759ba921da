#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace gaitdds::service {

// SIGINT/SIGTERM (stop) and SIGHUP (reload) as ordinary events. Construct it
// first thing in main(): it blocks the three signals in the calling thread,
// so every thread started afterwards (Fast DDS's included) inherits the mask,
// and one thread waits for them with sigwait(). Nothing runs in
// signal-handler context. A SIGHUP is counted; a program that reloads
// nothing (accepts_reload() never called) logs that it ignored it.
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

  // SIGHUPs received so far.
  [[nodiscard]] std::uint64_t reload_requests();
  // Waits at most `timeout` for a stop or for more than `seen` SIGHUPs.
  void wait_for_stop_or_reload(std::chrono::milliseconds timeout, std::uint64_t seen);
  // This program acts on SIGHUP: it is no longer logged as ignored.
  void accepts_reload() { reload_accepted_ = true; }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool requested_ = false;
  int signal_number_ = 0;
  std::uint64_t reload_requests_ = 0;
  std::atomic<bool> reload_accepted_{false};
  std::atomic<bool> waiter_done_{false};
  std::thread waiter_;
};

}  // namespace gaitdds::service
