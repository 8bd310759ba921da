#include "gaitdds/mcu_link/pseudo_terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "gaitdds/mcu_link/byte_link.hpp"

namespace gaitdds::mcu_link {

PseudoTerminal::PseudoTerminal(std::string symlink_path) : symlink_path_(std::move(symlink_path)) {
  // Non-blocking: while no bridge reads the other end, writes fail instead
  // of stopping the caller's 200 Hz pacing.
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (master_fd_ < 0 || ::grantpt(master_fd_) != 0 || ::unlockpt(master_fd_) != 0) {
    throw LinkError(std::string("cannot allocate a pseudo-terminal: ") + std::strerror(errno));
  }
  slave_path_ = ::ptsname(master_fd_);
  // Raw from the start, so nothing written before the bridge opens its end
  // is echoed back or line-edited.
  slave_keepalive_fd_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios tio{};
  if (slave_keepalive_fd_ < 0 || ::tcgetattr(slave_keepalive_fd_, &tio) != 0) {
    throw LinkError("cannot open pseudo-terminal " + slave_path_ + ": " + std::strerror(errno));
  }
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_keepalive_fd_, TCSANOW, &tio);
  if (!symlink_path_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(symlink_path_, ignored);
    std::filesystem::create_symlink(slave_path_, symlink_path_);
  }
}

PseudoTerminal::~PseudoTerminal() {
  if (!symlink_path_.empty()) {
    std::error_code ignored;
    if (std::filesystem::read_symlink(symlink_path_, ignored) == slave_path_) {
      std::filesystem::remove(symlink_path_, ignored);
    }
  }
  ::close(slave_keepalive_fd_);
  ::close(master_fd_);
}

WriteResult PseudoTerminal::write(std::span<const std::uint8_t> bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(master_fd_, bytes.data() + written, bytes.size() - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EAGAIN && written > 0) {
      pollfd pfd{master_fd_, POLLOUT, 0};  // finish a frame once started
      ::poll(&pfd, 1, 5);
      continue;
    }
    if (n < 0 && errno == EINTR) {
      continue;
    }
    return WriteResult::NotSent;  // buffer full (nobody reads) or the pty is gone
  }
  return WriteResult::Sent;
}

ReadResult PseudoTerminal::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  pollfd pfd{master_fd_, POLLIN, 0};
  if (::poll(&pfd, 1, static_cast<int>(timeout.count())) <= 0 || (pfd.revents & POLLIN) == 0) {
    return {0, true};
  }
  const ssize_t n = ::read(master_fd_, buffer.data(), buffer.size());
  return {n > 0 ? static_cast<std::size_t>(n) : 0, true};
}

}  // namespace gaitdds::mcu_link
