// Writes the estimate-path fuzz target's first inputs (imu_records.hpp): the
// simulated demo walk as the MCU would send it, 0.5 s standing then walking,
// level and on stairs, so that the fuzzer starts from answers that are valid.
//   make_estimate_path_seeds DIR
#include <cstdio>
#include <fstream>
#include <string>

#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/offline/sim/scenarios.hpp"
#include "imu_records.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_estimate_path_seeds DIR\n");
    return 2;
  }
  using namespace gaitdds;
  const auto walk = offline::sim::GaitSimulator(offline::sim::named_scenario("demo", 3)).simulate();
  const mcu_link::SensorRanges ranges;
  const core::signal::MountingConfig mounting;
  const std::size_t standing_end = 600;  // the demo stands for its first 3 s
  const std::size_t starts[] = {standing_end - 100, 3'000, 10'800};
  for (std::size_t s = 0; s < std::size(starts); ++s) {
    std::vector<std::uint8_t> bytes;
    for (std::size_t i = starts[s]; i < starts[s] + 1'000 && i < walk.size(); ++i) {
      fuzz::ImuRecord r;
      r.acc_counts = mcu_link::acc_to_counts(walk.acc_mps2[i], ranges, mounting);
      r.gyro_counts = mcu_link::gyro_to_counts(walk.gyro_radps[i], ranges, mounting);
      fuzz::append_record(bytes, r);
    }
    const std::string path = std::string(argv[1]) + "/walk-" + std::to_string(s);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  return 0;
}
