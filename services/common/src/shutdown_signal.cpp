#include "gaitdds/service/shutdown_signal.hpp"

#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

namespace gaitdds::service {
namespace {

sigset_t handled_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

}  // namespace

ShutdownSignal::ShutdownSignal() {
  const sigset_t set = handled_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this, set] {
    int received = 0;
    while (sigwait(&set, &received) == 0 && received == SIGHUP) {
      if (!reload_accepted_) {
        spdlog::warn("SIGHUP ignored: this program reloads nothing; restart it to apply a changed configuration");
      }
      {
        std::lock_guard lock(mutex_);
        ++reload_requests_;
      }
      changed_.notify_all();
    }
    waiter_done_ = true;
    request(received);
  });
}

ShutdownSignal::~ShutdownSignal() {
  if (!waiter_done_) {
    // Wake the waiter with a signal of the blocked set, sent to that thread only.
    pthread_kill(waiter_.native_handle(), SIGTERM);
  }
  waiter_.join();
}

bool ShutdownSignal::wait_for(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [this] { return requested_; });
}

bool ShutdownSignal::requested() {
  std::lock_guard lock(mutex_);
  return requested_;
}

int ShutdownSignal::signal_number() {
  std::lock_guard lock(mutex_);
  return signal_number_;
}

std::uint64_t ShutdownSignal::reload_requests() {
  std::lock_guard lock(mutex_);
  return reload_requests_;
}

void ShutdownSignal::wait_for_stop_or_reload(std::chrono::milliseconds timeout, std::uint64_t seen) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return requested_ || reload_requests_ > seen; });
}

void ShutdownSignal::request(int signal_number) {
  {
    std::lock_guard lock(mutex_);
    if (requested_) {
      return;
    }
    requested_ = true;
    signal_number_ = signal_number;
  }
  changed_.notify_all();
}

}  // namespace gaitdds::service
