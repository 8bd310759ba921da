#pragma once

#include <string>

#include "gaitdds/mcu_link/byte_link.hpp"

namespace gaitdds::mcu_link {

// The MCU end of a pseudo-terminal pair: what a serial cable looks like to a
// test or to gait-mcu-sim. The other end (slave_path(), or the symlink) is
// opened by the sensor bridge like any serial device. Closing this end is
// the cable being pulled: the bridge's reads fail with a hang-up.
class PseudoTerminal final : public ByteLink {
 public:
  // Throws LinkError if no pty can be allocated. With a non-empty
  // `symlink_path`, that path is (re)pointed at the slave device so a bridge
  // configuration can name a fixed path.
  explicit PseudoTerminal(std::string symlink_path = {});
  ~PseudoTerminal() override;

  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }

  ReadResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  WriteResult write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::uint64_t reconnects() const override { return 0; }
  [[nodiscard]] std::string describe() const override { return "pty " + slave_path_; }

 private:
  int master_fd_ = -1;
  int slave_keepalive_fd_ = -1;  // keeps the pty open while no bridge has it
  std::string slave_path_;
  std::string symlink_path_;
};

}  // namespace gaitdds::mcu_link
