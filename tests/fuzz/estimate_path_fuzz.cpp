// libFuzzer target: the whole estimate path without DDS, from the bytes of
// IMU frames to the frame the MCU gets (imu_records.hpp: what the input
// means). Each record becomes an MCU frame, goes through the frame decoder,
// the bridge's uplink checks, rate monitor and unit conversion, both
// services (pipeline, network, outputs, vetting) and the downlink gate. The
// invariant: no frame goes down valid with a value a prosthesis must not act
// on, and every invalid frame names a reason (test::unsafe_because).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "../lib/estimate_path.hpp"
#include "../lib/plausible_calibration.hpp"
#include "gaitdds/core/model/model_file.hpp"
#include "gaitdds/core/online/sample_rate_monitor.hpp"
#include "gaitdds/mcu_link/frame_codec.hpp"
#include "gaitdds/mcu_link/raw_units.hpp"
#include "gaitdds/sensor_bridge/uplink_checker.hpp"
#include "imu_records.hpp"

namespace {

using namespace gaitdds;

struct Models {
  core::model::Model estimator = core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / "estimator.model");
  core::model::Model classifier =
      core::model::load_model(std::filesystem::path(GAITDDS_MODELS_DIR) / "classifier.model");
};

// One run of the bridge and both services over the decoded frames.
class Bridge {
 public:
  explicit Bridge(const Models& models)
      : path_(models.estimator, models.classifier, test::plausible_device_calibration(), bounds_),
        uplink_(device_),
        rate_(200.0) {}

  void on_imu(const mcu_link::ImuSampleMessage& m) {
    const std::optional<sensor_bridge::CheckedImuSample> checked = uplink_.check(m);
    if (!checked) {
      return;  // a duplicate: never reaches the services
    }
    if (checked->step.kind == core::online::SequenceStep::Kind::Restart) {
      path_.restart_sequence();
      rate_.restart();
    }
    const bool rate_ok = rate_.add(m.seq, m.mcu_time_us);
    const sensor_bridge::SampleCondition condition{
        .input_fault = (checked->flags & msg::SAMPLE_FLAG_VALUE_INVALID) != 0,
        .saturated = checked->imu.acc_saturated || checked->imu.gyro_saturated,
        .rate_ok = rate_ok};
    const auto sample = core::signal::SagittalSample::from_shank_frame(checked->imu.acc_mps2, checked->imu.gyro_radps);
    now_ns_ += 5'000'000;
    const std::optional<mcu_link::EstimateMessage> frame = path_.answer(m.seq, sample, condition, now_ns_);
    if (!frame) {
      std::fprintf(stderr, "no frame for seq %u\n", m.seq);
      std::abort();
    }
    if (const std::optional<std::string> unsafe = test::unsafe_because(*frame, bounds_)) {
      std::fprintf(stderr, "unsafe frame for seq %u: %s\n", m.seq, unsafe->c_str());
      std::abort();
    }
  }

 private:
  core::online::EstimateBounds bounds_;
  sensor_bridge::DeviceConfig device_{0, "d", {}, {}, 1.0};
  test::EstimatePath path_;
  sensor_bridge::UplinkChecker uplink_;
  core::online::SampleRateMonitor rate_;
  std::int64_t now_ns_ = 0;
};

}  // namespace

// The services' log lines (calibration adopted, estimates refused) would
// bury the fuzzer's own output.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::off);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Models models;
  Bridge bridge(models);
  mcu_link::FrameDecoder decoder([&](const mcu_link::Message& m) {
    if (const auto* imu = std::get_if<mcu_link::ImuSampleMessage>(&m)) {
      bridge.on_imu(*imu);
    }
  });
  fuzz::McuClock mcu;
  for (const fuzz::ImuRecord& record : fuzz::parse_records({data, size})) {
    decoder.feed(mcu_link::encode_frame(mcu.next(record)));
  }
  return 0;
}
