#pragma once

#include <gaitdds/msg/gaitdds.h>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::tools {

// Recording labels ↔ the topics' LocomotionMode. Only gait modes map; a
// label that is not one (NW, unlabelled) has no LocomotionMode.
[[nodiscard]] inline msg::LocomotionMode to_locomotion_mode(offline::formats::ModeLabel mode) {
  switch (mode) {
    case offline::formats::ModeLabel::StairAscent:
      return msg::STAIR_ASCENT;
    case offline::formats::ModeLabel::StairDescent:
      return msg::STAIR_DESCENT;
    default:
      return msg::LEVEL_WALKING;
  }
}

[[nodiscard]] inline offline::formats::ModeLabel to_mode_label(msg::LocomotionMode mode) {
  switch (mode) {
    case msg::STAIR_ASCENT:
      return offline::formats::ModeLabel::StairAscent;
    case msg::STAIR_DESCENT:
      return offline::formats::ModeLabel::StairDescent;
    default:
      return offline::formats::ModeLabel::LevelWalking;
  }
}

}  // namespace gaitdds::tools
