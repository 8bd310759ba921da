#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "gaitdds/core/io/calibration_file.hpp"
#include "gaitdds/core/model/model.hpp"
#include "gaitdds/core/model/predictor.hpp"
#include "gaitdds/core/online/device_pipeline.hpp"
#include "gaitdds/core/online/output_smoother.hpp"
#include "gaitdds/service/calibration_policy.hpp"
#include "gaitdds/service/service_warnings.hpp"

namespace gaitdds::service {

// One IMU sample as the estimator and the classifier see it: its sagittal
// channels (SagittalSample::from_shank_frame).
struct InferenceInput {
  std::string device_id;
  std::uint32_t seq = 0;
  core::signal::SagittalSample sample;
  bool flagged_invalid = false;   // the bridge said the MCU could not read the IMU
  std::int64_t wall_time_ns = 0;  // when it arrived (Unix ns): stamps a calibration it completes
  std::int64_t monotonic_ns = 0;  // when it arrived (monotonic ns): how long its device has been idle
};

// What the engine made of one sample.
struct InferenceStep {
  bool known_device = false;  // false: not in `devices:`, ignored (nothing below is set)
  core::online::DeviceStepResult device;
  // The network's outputs in their real units when device.readiness is
  // Valid; empty otherwise. Valid until the next step().
  std::span<const float> outputs;
  // Publish this calibration: an online calibration finished with this
  // sample, or the device came back after being released and starts from
  // the calibration it had (the topic no longer holds it).
  std::optional<core::io::DeviceCalibration> calibration_to_publish;
  // The device's features cannot be trusted yet (a start, restart or long
  // gap): its recent samples from the bridge would settle it at once.
  bool wants_history = false;
};

// Totals over every device, for gait/status.
struct InferenceTotals {
  std::uint64_t rejected_samples = 0;  // unknown devices, invalid values, duplicates
  std::uint64_t sequence_gaps = 0;
  std::uint64_t warm_starts = 0;       // times a device was settled by the bridge's history
  std::uint64_t released_devices = 0;  // forgotten after idle_release_ns without a sample
};

// The estimator's and the classifier's work without DDS: per device a
// DevicePipeline (sequence, preprocessing, standstill, online calibration),
// then one network. The service shell (InferenceService) turns gait/imu
// messages into step() calls and the results into estimates. Not
// thread-safe: the shell holds one lock around every call.
class InferenceEngine {
 public:
  struct Settings {
    std::set<std::string> devices;  // empty: every device
    core::online::DevicePipelineConfig pipeline;
    // A device without a sample for this long is released (its filters,
    // window and counters); 0: never. Its calibration is remembered.
    std::int64_t idle_release_ns = 0;
    // The network's outputs averaged over this many consecutive valid
    // samples of a device (1: as the network answers): a classifier's
    // probabilities, an estimator's slope alone. Any sample that is not
    // Valid starts the average afresh.
    std::size_t output_smoothing_samples = 1;
  };

  InferenceEngine(Settings settings, core::model::Model model, CalibrationPolicy calibration);
  InferenceEngine(const InferenceEngine&) = delete;
  InferenceEngine& operator=(const InferenceEngine&) = delete;

  InferenceStep step(const InferenceInput& input);
  // A calibration another service published on gait/calibration. Returns
  // true when the device now uses it.
  bool adopt_published_calibration(const std::string& device_id, const core::io::DeviceCalibration& calibration);
  // The device's samples from before this engine's start or its last long
  // gap (the bridge's gait/imu_history), oldest first: replayed through its
  // filters without answers (DevicePipeline::warm_start). Returns the
  // number replayed, 0 when not needed or when they do not reach the
  // device's newest samples.
  std::size_t warm_start(const std::string& device_id, std::span<const InferenceInput> history);
  // Answers with `model` from the next sample on (a reload: SIGHUP). The
  // devices' filters, windows and calibrations carry on, so the model must
  // take the same features; std::invalid_argument otherwise (nothing changes).
  void replace_model(core::model::Model model);
  // Releases every device whose last sample arrived idle_release_ns or more
  // before `now_ns` (monotonic); returns their ids. A device that has not
  // sent a sample yet (created by a calibration or a label) is kept.
  std::vector<std::string> release_idle_devices(std::int64_t now_ns);
  // The subject's mode button: online calibration uses level walking only.
  void set_mode_label(const std::string& device_id, bool level_walking);

  [[nodiscard]] const core::model::Model& model() const { return model_; }
  [[nodiscard]] const CalibrationPolicy& calibration() const { return calibration_; }
  [[nodiscard]] InferenceTotals totals() const;
  [[nodiscard]] std::size_t device_count() const { return devices_.size(); }
  // "left_shank, right_shank calibrating 40%": for the status message.
  [[nodiscard]] std::string device_summary() const;
  [[nodiscard]] ServiceWarnings& warnings() { return warnings_; }

 private:
  struct ServedDevice {
    core::online::DevicePipeline pipeline;
    core::online::OutputSmoother smoother;
    std::int64_t last_sample_ns = 0;    // monotonic; 0: no sample yet
    bool announce_calibration = false;  // came back remembered: publish its calibration once
  };
  ServedDevice* device_for(const std::string& id);
  void report_input_problems(const InferenceInput& input, const core::online::DeviceStepResult& result);
  void record_online_result(const std::string& id, const core::io::DeviceCalibration& calibration);

  Settings settings_;
  core::model::Model model_;
  core::model::SingleSamplePredictor predictor_;
  std::vector<float> window_;
  CalibrationPolicy calibration_;
  std::map<std::string, ServedDevice> devices_;
  std::uint64_t unknown_device_samples_ = 0;
  std::uint64_t warm_starts_ = 0;
  std::uint64_t released_devices_ = 0;
  core::online::DeviceCounters released_counters_;  // so the totals never go backwards
  ServiceWarnings warnings_;
  RateLimitedLog unknown_device_log_, gap_log_, fault_log_;
};

}  // namespace gaitdds::service
