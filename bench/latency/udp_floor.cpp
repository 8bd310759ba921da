// gait-udp-floor: the physical floor under the end-to-end latency benchmark
// (bench/latency/run.sh): a plain UDP ping-pong between two processes at
// 200 Hz — no DDS, no serialisation, no computation.
//
//   gait-udp-floor echo --listen ADDR:PORT        sends every datagram back at once
//   gait-udp-floor ping --to ADDR:PORT --seconds S sends a 64-byte datagram every 5 ms
//       (about the size of a gait/imu sample) and times each until it is back
//
// Times are CLOCK_MONOTONIC of the pinging process; ping prints one line
//   floor: N samples, median X us, p99 X us, p99.9 X us, max X us, lost N
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "latency_summary.hpp"

namespace {

using gaitdds::service::monotonic_ns;

constexpr std::size_t kDatagramBytes = 64;
constexpr std::int64_t kPeriodNs = 5'000'000;  // 200 Hz

sockaddr_in parse_address(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  sockaddr_in address{};
  address.sin_family = AF_INET;
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool port_ok = !port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos &&
                       std::stoi(port) >= 1 && std::stoi(port) <= 65535;
  if (!port_ok || inet_pton(AF_INET, text.substr(0, colon).c_str(), &address.sin_addr) != 1) {
    throw std::invalid_argument("'" + text + "' is not IPV4:PORT");
  }
  address.sin_port = htons(static_cast<std::uint16_t>(std::stoi(port)));
  return address;
}

class UdpSocket {
 public:
  UdpSocket() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    if (fd_ < 0) {
      throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    }
  }
  ~UdpSocket() { ::close(fd_); }
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  [[nodiscard]] int fd() const { return fd_; }

 private:
  int fd_;
};

int run_echo(const std::string& listen, gaitdds::service::ShutdownSignal& shutdown) {
  UdpSocket socket;
  const sockaddr_in address = parse_address(listen);
  if (::bind(socket.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    throw std::runtime_error("bind " + listen + ": " + std::strerror(errno));
  }
  std::printf("gait-udp-floor: answering on %s\n", listen.c_str());
  std::fflush(stdout);
  std::array<char, 256> buffer{};
  while (!shutdown.requested()) {
    pollfd p{socket.fd(), POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) {
      continue;
    }
    sockaddr_in from{};
    socklen_t from_length = sizeof(from);
    const ssize_t n =
        ::recvfrom(socket.fd(), buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n > 0) {
      ::sendto(socket.fd(), buffer.data(), static_cast<std::size_t>(n), 0, reinterpret_cast<const sockaddr*>(&from),
               from_length);
    }
  }
  return 0;
}

int run_ping(const std::string& to, double seconds, gaitdds::service::ShutdownSignal& shutdown) {
  UdpSocket socket;
  const sockaddr_in address = parse_address(to);
  if (::connect(socket.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    throw std::runtime_error("connect " + to + ": " + std::strerror(errno));
  }
  const auto samples = static_cast<std::size_t>(seconds * 1e9 / static_cast<double>(kPeriodNs));
  std::vector<std::int64_t> sent_ns(samples, -1);
  std::vector<double> latencies_us;
  latencies_us.reserve(samples);
  std::array<char, kDatagramBytes> datagram{};
  // Answers are read between sends, until the next send is due.
  const auto receive_until = [&](std::int64_t deadline_ns) {
    while (true) {
      const std::int64_t left_ns = deadline_ns - monotonic_ns();
      pollfd p{socket.fd(), POLLIN, 0};
      if (left_ns <= 0 || ::poll(&p, 1, static_cast<int>(left_ns / 1'000'000) + 1) <= 0) {
        return;
      }
      std::array<char, 256> answer{};
      const ssize_t n = ::recv(socket.fd(), answer.data(), answer.size(), MSG_DONTWAIT);
      const std::int64_t now = monotonic_ns();
      std::uint32_t seq = 0;
      if (n >= static_cast<ssize_t>(sizeof(seq))) {
        std::memcpy(&seq, answer.data(), sizeof(seq));
        if (seq < samples && sent_ns[seq] >= 0) {
          latencies_us.push_back(static_cast<double>(now - sent_ns[seq]) / 1000.0);
          sent_ns[seq] = -1;  // a duplicate does not count twice
        }
      }
    }
  };
  std::int64_t next_ns = monotonic_ns();
  std::size_t sent = 0;
  for (std::uint32_t seq = 0; seq < samples && !shutdown.requested(); ++seq) {
    receive_until(next_ns);
    std::memcpy(datagram.data(), &seq, sizeof(seq));
    sent_ns[seq] = monotonic_ns();
    if (::send(socket.fd(), datagram.data(), datagram.size(), 0) == static_cast<ssize_t>(datagram.size())) {
      ++sent;
    }
    next_ns += kPeriodNs;
  }
  receive_until(monotonic_ns() + 200'000'000);  // the last answers
  gaitdds::bench::print_round_trips("floor", latencies_us, sent);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  gaitdds::service::ShutdownSignal shutdown;
  CLI::App app{"gait-udp-floor: plain UDP ping-pong at 200 Hz, the floor under bench/latency/run.sh"};
  std::string listen;
  std::string to;
  double seconds = 60.0;
  auto* echo = app.add_subcommand("echo", "send every datagram back at once");
  echo->add_option("--listen", listen, "IPV4:PORT")->required();
  auto* ping = app.add_subcommand("ping", "send a datagram every 5 ms and time each until it is back");
  ping->add_option("--to", to, "IPV4:PORT of the echo")->required();
  ping->add_option("--seconds", seconds, "how long")->check(CLI::Range(1.0, 3600.0));
  app.require_subcommand(1);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    return echo->parsed() ? run_echo(listen, shutdown) : run_ping(to, seconds, shutdown);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-udp-floor: %s\n", e.what());
    return 2;
  }
}
