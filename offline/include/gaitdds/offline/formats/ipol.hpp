#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::formats::ipol {

// The IPOL reference gait data set (Voisard et al. 2023), as described in
// ../shared/data/ipol-foot-events/README: Xsens MTw on each instep at 100 Hz,
// and hand-checked footsteps (toe-off → heel strike) per foot.

// One foot sensor file on its PacketCounter grid: sample i is packet i.
// Packets the receiver lost (gaps in PacketCounter) are linearly
// interpolated and counted; before the first packet the first is held; a
// packet logged twice (the same counter again) is kept once and counted.
struct FootRecording {
  double sample_rate_hz = 100.0;
  std::vector<signal::Vec3> acc_mps2;
  std::vector<signal::Vec3> gyro_radps;
  std::size_t lost_packets = 0;
  std::size_t duplicate_packets = 0;
};
// Throws std::runtime_error "<file>:<line>: <problem>".
[[nodiscard]] FootRecording read_foot_file(const std::filesystem::path& path);

// A trial's metadata: the walking part, the U-turn, and each foot's steps as
// [toe-off, heel strike] sample indices (PacketCounter values).
struct Trial {
  int subject = 0;
  int trial = 0;
  std::pair<long, long> walking;
  std::pair<long, long> u_turn;
  std::vector<std::pair<long, long>> left_steps;
  std::vector<std::pair<long, long>> right_steps;
};
// Throws std::runtime_error "<file>: <field>: <problem>".
[[nodiscard]] Trial read_trial(const std::filesystem::path& json_path);

}  // namespace gaitdds::offline::formats::ipol
