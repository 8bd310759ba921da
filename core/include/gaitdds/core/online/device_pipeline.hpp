#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "gaitdds/core/online/sequence_tracker.hpp"
#include "gaitdds/core/online/standstill_detector.hpp"
#include "gaitdds/core/online/swing_direction_check.hpp"
#include "gaitdds/core/paper_constants.hpp"
#include "gaitdds/core/signal/normalization.hpp"
#include "gaitdds/core/signal/preprocessor.hpp"

namespace gaitdds::core::online {

// Why an estimate for a sample may or may not be used; mirrors the IDL's EstimateStatus.
enum class Readiness {
  Valid,        // the window is full and normalised, the device is walking
  Calibrating,  // no normalisation for this device yet
  NotWalking,   // standing still
  InputGap,     // the window is refilling, or its integrators settling, after a start, a long gap or invalid input
  Fault,        // this sample was invalid, duplicated or out of order: it was not used
};
[[nodiscard]] const char* to_string(Readiness readiness);

// The physical range of the sensor: a value beyond it (or beyond float, which
// the network window is made of) cannot be a measurement. Defaults: the full
// scale of the MCU protocol's int16 counts at the bridge's default ranges
// (16 g, 2000 °/s).
struct InputLimits {
  double acc_limit_mps2 = 16.0 * 9.80665;
  double gyro_limit_radps = 2000.0 * 3.14159265358979323846 / 180.0;

  [[nodiscard]] bool contains(const signal::SagittalSample& sample) const;
  // Throws std::invalid_argument naming the limit that is not sane.
  void validate() const;
};

struct DevicePipelineConfig {
  signal::FeatureConfig features;
  InputLimits input_limits;
  StandstillConfig standstill;
  SwingDirectionConfig swing_direction;
  // Gaps up to this many missing samples are bridged by linear interpolation
  // between the samples either side; longer ones restart the window.
  std::uint32_t max_bridged_gap_samples = 4;
  // After a start or a restart the pseudo-integrated features (angle, τ = 1 s)
  // start from rest; mid-stride that is wrong and decays only with τ, so the
  // estimates are garbage for seconds (measured: wrong mode for 2.5 s after a
  // 2 s cut). Not valid until this many samples have passed (3 τ: 5 % left)
  // or the device has been standing since the (re)start, where rest is
  // right. A stance pause after a start in motion is not such a standstill:
  // the filters started off the walker's state and are still settling.
  double restart_settle_s = 3.0;
  // Online calibration: this much walking (not standing, mode label level or
  // unknown) is accumulated before the normalisation is computed...
  double online_calibration_walking_s = 20.0;
  // ...leaving out the first samples after a start from standing or a mode
  // label change, as the paper leaves out ±1.29 s around transitions.
  std::size_t online_calibration_settle_samples = paper::kTransitionMarginSamples;
};

struct DeviceInput {
  std::uint32_t seq = 0;
  signal::SagittalSample sample;
  bool flagged_invalid = false;  // the bridge marked it (SAMPLE_FLAG_VALUE_INVALID)
};

struct DeviceStepResult {
  Readiness readiness = Readiness::InputGap;
  bool window_ready = false;           // window() holds a full normalised window for this sample
  std::uint32_t missing_before = 0;    // samples lost just before this one
  bool gap_bridged = false;            // ... and bridged by interpolation
  bool calibration_completed = false;  // online calibration finished with this sample
  bool swinging_backwards = false;     // Fault because the sensor sees the swing backwards (mounting)
};

struct DeviceCounters {
  std::uint64_t samples = 0;
  std::uint64_t invalid_samples = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t gaps = 0;
  std::uint64_t missing_samples = 0;
  std::uint64_t bridged_samples = 0;
  std::uint64_t window_restarts = 0;  // long gaps, sequence restarts
};

// Everything the estimator and the classifier do per device before the
// network: sequence tracking and gap handling, the paper's preprocessing,
// standstill detection and online calibration. One instance per device_id.
class DevicePipeline {
 public:
  explicit DevicePipeline(const DevicePipelineConfig& config);

  DeviceStepResult step(const DeviceInput& input);

  // Whether the features cannot be trusted yet: after a start, a restart or
  // a long gap, until restart_settle_s of walking has passed (or standing).
  [[nodiscard]] bool settling() const { return unsettled_samples_left_ > 0; }
  // Rebuilds the signal state (filters, pseudo-integrators, window,
  // standstill) from `history`: this device's earlier samples from
  // elsewhere (the sensor bridge), oldest first. The history is replayed up
  // to the newest sample this pipeline has had, then the few held samples
  // (kRecentInputs at most) that came after the history's end; the state is
  // then what a pipeline that had stepped through those samples would have,
  // settling included, so "not valid before restart_settle_s of walking"
  // holds as before. Calibration, online calibration, counters and the
  // mounting check are kept. Returns the samples replayed: 0 when not
  // settling() or when the history does not reach the held samples
  // (nothing changed then).
  std::size_t warm_start(std::span<const DeviceInput> history);
  static constexpr std::size_t kRecentInputs = 64;

  void set_calibration(const signal::NormalizationStats& stats);
  // Starts accumulating a new normalisation from the walking that follows;
  // readiness is Calibrating until it completes.
  void start_online_calibration();
  // The subject's own mode label (hand-held button); online calibration uses
  // only level walking. std::nullopt = unknown.
  void set_mode_is_level(std::optional<bool> level);

  [[nodiscard]] const signal::FeatureWindow& window() const { return preprocessor_.window(); }
  [[nodiscard]] std::optional<signal::NormalizationStats> calibration() const { return calibration_; }
  [[nodiscard]] bool calibrating_online() const { return online_.has_value(); }
  [[nodiscard]] double online_calibration_progress() const;
  [[nodiscard]] const DeviceCounters& counters() const { return counters_; }
  // Why the last online calibration attempt was thrown away ("" if none was).
  [[nodiscard]] const std::string& calibration_error() const { return calibration_error_; }

 private:
  // What one sample did to the signal state: the part of step() that
  // warm_start() replays.
  struct SignalStep {
    bool duplicate = false;
    bool usable = false;  // finite, within the sensor's range, not flagged
    signal::PreprocessStatus status = signal::PreprocessStatus::WindowFilling;
    bool standing = false;
  };
  SignalStep advance(const DeviceInput& input, DeviceCounters& counters, DeviceStepResult& result);
  void remember(const DeviceInput& input);
  signal::PreprocessStatus feed(const signal::SagittalSample& sample);
  void bridge_gap(const signal::SagittalSample& next, std::uint32_t missing);
  void accumulate_calibration(bool standing, DeviceStepResult& result);
  void restart_window();
  // Valid, unless the sensor sees the swing backwards.
  Readiness walking_readiness(DeviceStepResult& result) const;

  DevicePipelineConfig config_;
  signal::Preprocessor preprocessor_;
  SequenceTracker sequence_;
  StandstillDetector standstill_;
  SwingDirectionCheck swing_direction_;
  std::optional<signal::SagittalSample> last_sample_;
  std::optional<signal::NormalizationStats> calibration_;
  std::optional<signal::NormalizationAccumulator> online_;
  std::size_t online_samples_needed_;
  std::optional<bool> mode_is_level_;
  std::size_t settled_samples_ = 0;  // walking samples since standing or a label change
  std::size_t restart_settle_samples_;
  std::size_t unsettled_samples_left_;  // after a (re)start, before the features can be trusted
  bool at_rest_since_restart_ = true;   // no movement since: a standstill settles the filters at once
  DeviceCounters counters_;
  std::string calibration_error_;
  // The newest inputs, a ring: what warm_start() adds to a history that ends before them.
  std::array<DeviceInput, kRecentInputs> recent_{};
  std::size_t recent_count_ = 0;
  std::size_t recent_next_ = 0;
};

}  // namespace gaitdds::core::online
