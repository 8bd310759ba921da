#include "gaitdds/mcu_link/serial_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <thread>
#include <utility>

namespace gaitdds::mcu_link {
namespace {

unsigned speed_code_for(unsigned baud_rate) {
  static constexpr std::array<std::pair<unsigned, speed_t>, 16> kRates = {{{9600, B9600},
                                                                           {19200, B19200},
                                                                           {38400, B38400},
                                                                           {57600, B57600},
                                                                           {115200, B115200},
                                                                           {230400, B230400},
                                                                           {460800, B460800},
                                                                           {500000, B500000},
                                                                           {576000, B576000},
                                                                           {921600, B921600},
                                                                           {1000000, B1000000},
                                                                           {1152000, B1152000},
                                                                           {1500000, B1500000},
                                                                           {2000000, B2000000},
                                                                           {3000000, B3000000},
                                                                           {4000000, B4000000}}};
  for (const auto& [rate, code] : kRates) {
    if (rate == baud_rate) {
      return code;
    }
  }
  throw LinkError("serial baud rate " + std::to_string(baud_rate) +
                  " is not supported (use 115200, 230400, 460800, 921600, 1000000, ... 4000000)");
}

}  // namespace

SerialLink::SerialLink(std::string device_path, unsigned baud_rate, std::chrono::milliseconds reconnect_interval)
    : path_(std::move(device_path)),
      baud_rate_(baud_rate),
      speed_code_(speed_code_for(baud_rate)),
      reconnect_interval_(reconnect_interval) {
  try_open();
}

SerialLink::~SerialLink() { close_device(); }

std::string SerialLink::describe() const { return "serial " + path_ + " @ " + std::to_string(baud_rate_) + " baud"; }

bool SerialLink::try_open() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_open_attempt_) {
    return false;
  }
  next_open_attempt_ = now + reconnect_interval_;
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    return false;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, static_cast<speed_t>(speed_code_));
  ::cfsetospeed(&tio, static_cast<speed_t>(speed_code_));
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    ::close(fd);
    return false;
  }
  // Whatever waited in the driver's buffer while nobody listened is stale.
  ::tcflush(fd, TCIFLUSH);
  if (opens_++ > 0) {
    ++reconnects_;
  }
  fd_ = fd;
  return true;
}

void SerialLink::close_device() {
  std::lock_guard lock(write_mutex_);
  const int fd = fd_.exchange(-1);
  if (fd >= 0) {
    ::close(fd);
  }
}

ReadResult SerialLink::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  if (fd_ < 0 && !try_open()) {
    std::this_thread::sleep_for(std::min(timeout, reconnect_interval_));
    return {0, false};
  }
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, static_cast<int>(timeout.count()));
  if (ready < 0) {
    return {0, true};  // EINTR: a signal, the caller looks at its stop flag
  }
  if (ready == 0) {
    return {0, true};
  }
  if ((pfd.revents & POLLIN) != 0) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) {
      return {static_cast<std::size_t>(n), true};
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      return {0, true};
    }
  }
  // Hang-up, error, or end of file: the device is gone.
  close_device();
  return {0, false};
}

WriteResult SerialLink::write(std::span<const std::uint8_t> bytes) {
  std::lock_guard lock(write_mutex_);
  const int fd = fd_;
  if (fd < 0) {
    return WriteResult::NotSent;
  }
  std::size_t written = 0;
  int stalls = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR) && ++stalls < 100) {
      pollfd pfd{fd, POLLOUT, 0};
      ::poll(&pfd, 1, 1);
      continue;
    }
    return WriteResult::NotSent;  // the reader thread notices the dead device and reconnects
  }
  return WriteResult::Sent;
}

}  // namespace gaitdds::mcu_link
