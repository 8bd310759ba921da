#pragma once

#include <cstdint>
#include <string>

#include "gaitdds/mcu_link/raw_units.hpp"

namespace gaitdds::mcu_sim {

// gait-mcu-sim's command line (see main.cpp for the meaning of each).
struct Options {
  std::string pty_path;
  std::string udp_bridge;
  std::string udp_listen = "127.0.0.1:0";
  std::string recording_path;
  std::string scenario = "transitions";
  std::uint64_t seed = 7;
  int device_index = 0;
  int devices = 1;  // device_index .. device_index + devices - 1
  mcu_link::SensorRanges ranges;
  std::string mounting = "+x,+y,+z";
  double start_delay_s = 2.0;
  std::int64_t period_offset_us = -1;  // < 0: the first sample when the start delay ends
  double linger_s = 1.0;
  double speed = 1.0;
  std::uint32_t first_seq = 0;
  unsigned drop_every = 0;
  unsigned corrupt_every = 0;
  unsigned garbage_every = 0;
  unsigned replay_every = 0;
  std::string auth_key_file;
  double print_every_s = 1.0;
  std::string uplink_log;
  std::string downlink_log;
};

}  // namespace gaitdds::mcu_sim
