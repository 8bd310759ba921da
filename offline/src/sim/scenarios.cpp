#include "gaitdds/offline/sim/scenarios.hpp"

#include <stdexcept>

namespace gaitdds::offline::sim {
namespace {

using formats::ModeLabel;

Scenario unseen_subject(std::vector<Segment> segments, std::uint64_t seed) {
  Scenario scenario;
  scenario.segments = std::move(segments);
  scenario.subject.stride_s = 1.07;
  scenario.subject.angle_scale = 1.04;
  scenario.sensor.height_above_ankle_m = 0.16;
  scenario.sensor.misalignment_deg = {4.0, -3.0, 5.0};
  scenario.seed = seed;
  scenario.subject_id = "unseen";
  return scenario;
}

}  // namespace

std::vector<std::string> scenario_names() { return {"demo", "transitions"}; }

Scenario named_scenario(const std::string& name, std::uint64_t seed) {
  if (name == "demo") {
    return unseen_subject({{ModeLabel::NotWalking, 3.0, 30.0},
                           {ModeLabel::LevelWalking, 15.0, 30.0},
                           {ModeLabel::StairAscent, 12.0, 30.0},
                           {ModeLabel::LevelWalking, 8.0, 30.0},
                           {ModeLabel::StairDescent, 12.0, 30.0},
                           {ModeLabel::LevelWalking, 8.0, 30.0},
                           {ModeLabel::NotWalking, 3.0, 30.0}},
                          seed);
  }
  if (name == "transitions") {
    return unseen_subject({{ModeLabel::LevelWalking, 6.0, 30.0},
                           {ModeLabel::StairAscent, 6.0, 30.0},
                           {ModeLabel::LevelWalking, 4.0, 30.0},
                           {ModeLabel::StairDescent, 6.0, 30.0},
                           {ModeLabel::LevelWalking, 4.0, 30.0}},
                          seed);
  }
  throw std::invalid_argument("unknown scenario '" + name + "' (known: demo, transitions)");
}

}  // namespace gaitdds::offline::sim
