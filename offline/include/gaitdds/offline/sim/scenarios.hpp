#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gaitdds/offline/realtime_names.hpp"
#include "gaitdds/offline/sim/gait_simulator.hpp"

namespace gaitdds::offline::sim {

// Named walks that tools and tests share, each of a subject the default
// models were not trained on (models/README.md).
//  "demo":        standing 3 s, level 15 s, 30° stairs up 12 s, level 8 s,
//                 stairs down 12 s, level 8 s, standing 3 s (61 s)
//  "transitions": level 6 s, up 6 s, level 4 s, down 6 s, level 4 s (26 s)
[[nodiscard]] Scenario named_scenario(const std::string& name, std::uint64_t seed);
[[nodiscard]] std::vector<std::string> scenario_names();

}  // namespace gaitdds::offline::sim
