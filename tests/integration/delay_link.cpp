// delay_link: a network link with delay, jitter and loss between the two
// network namespaces of the deployment tests, for a kernel without netem.
//
//   delay_link --devices BRIDGE_DEV COMPANION_DEV [--seed N]
//
// Creates two TUN devices; the test moves one into each namespace and gives
// them the two hosts' addresses (tests/integration/lib.sh). Every IP packet
// one host sends out of its device is held for DELAY_MS plus a uniform draw
// in [0, JITTER_MS] and then delivered to the other host, or dropped with
// probability LOSS_PERCENT. Each packet is held on its own, so jitter may
// reorder them, as netem's does.
//
// Settings come from stdin, one line each: "DELAY_MS JITTER_MS LOSS_PERCENT",
// for the packets read from then on (the start is 0 0 0). Prints "ready" once
// both devices exist, and when stopped (SIGTERM, SIGINT), per direction:
//   delay_link: bridge -> companion: N packets, D dropped, R refused by the device, held median M ms, max X ms
// where "held" is the time each delivered packet actually spent in the link.
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/signalfd.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <signal.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gaitdds/tools/command_line.hpp"

namespace {

using Clock = std::chrono::steady_clock;

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

std::runtime_error system_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

// A TUN device without packet information: reads and writes whole IP packets.
class TunDevice {
 public:
  explicit TunDevice(const std::string& name)
      : name_(name), fd_(::open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_.get() < 0) {
      throw system_error("/dev/net/tun");
    }
    if (name.empty() || name.size() >= IFNAMSIZ) {
      throw std::runtime_error("device name '" + name + "': 1 to " + std::to_string(IFNAMSIZ - 1) + " characters");
    }
    ifreq request{};
    request.ifr_flags = IFF_TUN | IFF_NO_PI;
    std::memcpy(request.ifr_name, name.c_str(), name.size());
    if (::ioctl(fd_.get(), TUNSETIFF, &request) < 0) {
      throw system_error("cannot create TUN device " + name);
    }
  }
  [[nodiscard]] int fd() const { return fd_.get(); }
  // The next packet, or nothing when none is waiting.
  [[nodiscard]] std::optional<std::vector<std::uint8_t>> read_packet() const {
    std::array<std::uint8_t, 65536> buffer{};
    const ssize_t n = ::read(fd_.get(), buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        return std::nullopt;
      }
      throw system_error("read from " + name_);
    }
    return std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + n);
  }
  // False when the kernel refused it (e.g. the device is down): the packet is lost, as on a cut cable.
  bool write_packet(const std::vector<std::uint8_t>& packet) const {
    return ::write(fd_.get(), packet.data(), packet.size()) == static_cast<ssize_t>(packet.size());
  }

 private:
  std::string name_;
  FileDescriptor fd_;
};

struct LinkSettings {
  double delay_ms = 0.0;
  double jitter_ms = 0.0;
  double loss_percent = 0.0;
};

// "DELAY_MS JITTER_MS LOSS_PERCENT", each in a sane range.
std::optional<LinkSettings> parse_settings(const std::string& line) {
  std::istringstream in(line);
  LinkSettings s;
  std::string rest;
  if (!(in >> s.delay_ms >> s.jitter_ms >> s.loss_percent) || (in >> rest)) {
    return std::nullopt;
  }
  const auto within = [](double v, double hi) { return v >= 0.0 && v <= hi; };
  if (!within(s.delay_ms, 1000.0) || !within(s.jitter_ms, 1000.0) || !within(s.loss_percent, 100.0)) {
    return std::nullopt;
  }
  return s;
}

// One direction of the link: the packets in flight, released when due.
class Direction {
 public:
  Direction(std::string name, const TunDevice& to) : name_(std::move(name)), to_(to) {}

  void take(std::vector<std::uint8_t> packet, Clock::time_point now, const LinkSettings& settings,
            std::mt19937_64& random) {
    ++packets_;
    if (std::uniform_real_distribution<double>(0.0, 100.0)(random) < settings.loss_percent) {
      ++dropped_;
      return;
    }
    const double hold_ms = settings.delay_ms + std::uniform_real_distribution<double>(0.0, settings.jitter_ms)(random);
    const auto due =
        now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(hold_ms));
    in_flight_.push({due, now, next_order_++, std::move(packet)});
  }

  void release_due(Clock::time_point now) {
    while (!in_flight_.empty() && in_flight_.top().due <= now) {
      const Held& held = in_flight_.top();
      if (to_.write_packet(held.packet)) {
        held_ms_.push_back(std::chrono::duration<double, std::milli>(now - held.taken).count());
      } else {
        ++refused_;
      }
      in_flight_.pop();
    }
  }

  [[nodiscard]] std::optional<Clock::time_point> next_due() const {
    return in_flight_.empty() ? std::nullopt : std::optional(in_flight_.top().due);
  }

  [[nodiscard]] std::string summary() {
    std::sort(held_ms_.begin(), held_ms_.end());
    const double median = held_ms_.empty() ? 0.0 : held_ms_[held_ms_.size() / 2];
    const double largest = held_ms_.empty() ? 0.0 : held_ms_.back();
    char text[256];
    std::snprintf(text, sizeof text,
                  "%s: %llu packets, %llu dropped, %llu refused by the device, held median %.2f ms, max %.2f ms",
                  name_.c_str(), static_cast<unsigned long long>(packets_), static_cast<unsigned long long>(dropped_),
                  static_cast<unsigned long long>(refused_), median, largest);
    return text;
  }

 private:
  struct Held {
    Clock::time_point due;
    Clock::time_point taken;
    std::uint64_t order;  // equal due times keep their arrival order
    std::vector<std::uint8_t> packet;
    bool operator>(const Held& other) const { return due != other.due ? due > other.due : order > other.order; }
  };
  std::string name_;
  const TunDevice& to_;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> in_flight_;
  std::uint64_t next_order_ = 0;
  std::uint64_t packets_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t refused_ = 0;
  std::vector<double> held_ms_;
};

// Lines from a non-blocking stdin, as they complete.
class SettingsInput {
 public:
  // False at end of input.
  bool read(LinkSettings& settings) {
    char chunk[512];
    const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
    if (n == 0) {
      return false;
    }
    if (n < 0) {
      return errno == EAGAIN || errno == EINTR;
    }
    pending_.append(chunk, static_cast<std::size_t>(n));
    for (std::size_t end = pending_.find('\n'); end != std::string::npos; end = pending_.find('\n')) {
      const std::string line = pending_.substr(0, end);
      pending_.erase(0, end + 1);
      if (const std::optional<LinkSettings> parsed = parse_settings(line)) {
        settings = *parsed;
        std::printf("delay_link: delay %.1f ms, jitter %.1f ms, loss %.1f %%\n", settings.delay_ms, settings.jitter_ms,
                    settings.loss_percent);
        std::fflush(stdout);
      } else {
        std::fprintf(stderr,
                     "delay_link: stdin: '%s' ignored: expected DELAY_MS JITTER_MS LOSS_PERCENT "
                     "(0-1000, 0-1000, 0-100)\n",
                     line.c_str());
      }
    }
    return true;
  }

 private:
  std::string pending_;
};

int stop_signal_fd() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  if (::sigprocmask(SIG_BLOCK, &signals, nullptr) < 0) {
    throw system_error("sigprocmask");
  }
  const int fd = ::signalfd(-1, &signals, SFD_CLOEXEC);
  if (fd < 0) {
    throw system_error("signalfd");
  }
  return fd;
}

timespec time_until(std::optional<Clock::time_point> due, Clock::time_point now) {
  const auto wait = due ? std::max(Clock::duration::zero(), *due - now) : std::chrono::seconds(1);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

void run(const std::string& bridge_name, const std::string& companion_name, std::uint64_t seed) {
  const FileDescriptor stop(stop_signal_fd());
  const TunDevice bridge(bridge_name);
  const TunDevice companion(companion_name);
  if (::fcntl(STDIN_FILENO, F_SETFL, ::fcntl(STDIN_FILENO, F_GETFL) | O_NONBLOCK) < 0) {
    throw system_error("stdin");
  }
  Direction to_companion("bridge -> companion", companion);
  Direction to_bridge("companion -> bridge", bridge);
  std::mt19937_64 random(seed);
  LinkSettings settings;
  SettingsInput input;
  bool reading_input = true;
  std::printf("ready\n");
  std::fflush(stdout);

  for (;;) {
    const auto now = Clock::now();
    std::optional<Clock::time_point> due = to_companion.next_due();
    if (const auto other = to_bridge.next_due(); other && (!due || *other < *due)) {
      due = other;
    }
    std::array<pollfd, 4> fds{{{stop.get(), POLLIN, 0},
                               {bridge.fd(), POLLIN, 0},
                               {companion.fd(), POLLIN, 0},
                               {reading_input ? STDIN_FILENO : -1, POLLIN, 0}}};
    const timespec timeout = time_until(due, now);
    if (::ppoll(fds.data(), fds.size(), &timeout, nullptr) < 0 && errno != EINTR) {
      throw system_error("ppoll");
    }
    if (fds[0].revents != 0) {
      break;
    }
    if (fds[3].revents != 0) {
      reading_input = input.read(settings);
    }
    const auto arrived = Clock::now();
    const auto drain = [&](const TunDevice& device, Direction& direction) {
      while (std::optional<std::vector<std::uint8_t>> packet = device.read_packet()) {
        direction.take(std::move(*packet), arrived, settings, random);
      }
    };
    if (fds[1].revents != 0) {
      drain(bridge, to_companion);
    }
    if (fds[2].revents != 0) {
      drain(companion, to_bridge);
    }
    const auto released = Clock::now();
    to_companion.release_due(released);
    to_bridge.release_due(released);
  }
  std::printf("delay_link: %s\ndelay_link: %s\n", to_companion.summary().c_str(), to_bridge.summary().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> devices;
  std::uint64_t seed = 1;
  CLI::App app("gaitdds tests: a link with delay, jitter and loss between two network namespaces (TUN devices)");
  app.add_option("--devices", devices, "the two TUN devices to create: the bridge's, the companion's")
      ->required()
      ->expected(2);
  app.add_option("--seed", seed, "of the jitter and loss draws");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    run(devices[0], devices[1], seed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "delay_link: %s\n", e.what());
    return 1;
  }
  return 0;
}
