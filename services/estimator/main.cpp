// estimator: gait/imu → gait phase and stair slope (paper section II) on gait/phase.
#include "gaitdds/estimator/phase_output.hpp"
#include "gaitdds/service/inference_main.hpp"

int main(int argc, char** argv) {
  return gaitdds::service::run_inference_service<gaitdds::estimator::PhaseOutput>(
      argc, argv,
      "estimator: continuous gait phase and stair slope from each device's gait/imu, one gait/phase estimate per "
      "sample");
}
