// classifier: gait/imu → locomotion mode (level walking, stair ascent, stair descent) on gait/mode.
#include "gaitdds/classifier/mode_output.hpp"
#include "gaitdds/service/inference_main.hpp"

int main(int argc, char** argv) {
  return gaitdds::service::run_inference_service<gaitdds::classifier::ModeOutput>(
      argc, argv,
      "classifier: locomotion mode (level walking, stair ascent, stair descent) from each device's gait/imu, one "
      "gait/mode estimate per sample");
}
