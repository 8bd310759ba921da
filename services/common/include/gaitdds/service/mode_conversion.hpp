#pragma once

#include <gaitdds/msg/gaitdds.h>

#include "gaitdds/core/io/recording.hpp"

namespace gaitdds::service {

// Recording labels ↔ the topics' LocomotionMode. Only gait modes map; a
// label that is not one (NW, unlabelled) has no LocomotionMode.
[[nodiscard]] inline msg::LocomotionMode to_locomotion_mode(core::io::ModeLabel mode) {
  switch (mode) {
    case core::io::ModeLabel::StairAscent:
      return msg::STAIR_ASCENT;
    case core::io::ModeLabel::StairDescent:
      return msg::STAIR_DESCENT;
    default:
      return msg::LEVEL_WALKING;
  }
}

[[nodiscard]] inline core::io::ModeLabel to_mode_label(msg::LocomotionMode mode) {
  switch (mode) {
    case msg::STAIR_ASCENT:
      return core::io::ModeLabel::StairAscent;
    case msg::STAIR_DESCENT:
      return core::io::ModeLabel::StairDescent;
    default:
      return core::io::ModeLabel::LevelWalking;
  }
}

}  // namespace gaitdds::service
