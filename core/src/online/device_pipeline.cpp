#include "gaitdds/core/online/device_pipeline.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gaitdds::core::online {

const char* to_string(Readiness readiness) {
  switch (readiness) {
    case Readiness::Valid:
      return "valid";
    case Readiness::Calibrating:
      return "calibrating";
    case Readiness::NotWalking:
      return "not walking";
    case Readiness::InputGap:
      return "input gap";
    case Readiness::Fault:
      return "fault";
  }
  return "?";
}

DevicePipeline::DevicePipeline(const DevicePipelineConfig& config)
    : config_(config),
      preprocessor_(config.features),
      standstill_(config.standstill, config.features.sample_rate_hz),
      swing_direction_(config.swing_direction, config.features.sample_rate_hz),
      online_samples_needed_(
          static_cast<std::size_t>(std::lround(config.online_calibration_walking_s * config.features.sample_rate_hz))),
      restart_settle_samples_(
          static_cast<std::size_t>(std::lround(config.restart_settle_s * config.features.sample_rate_hz))),
      unsettled_samples_left_(restart_settle_samples_) {}

Readiness DevicePipeline::walking_readiness(DeviceStepResult& result) const {
  // Unknown (the first second of movement after a start) counts as forward:
  // refusing it would cost every start two strides for a check that a
  // mounting passes once and keeps passing.
  if (swing_direction_.verdict() != SwingDirectionCheck::Verdict::Backward) {
    return Readiness::Valid;
  }
  result.swinging_backwards = true;
  return Readiness::Fault;
}

void DevicePipeline::restart_window() {
  preprocessor_.reset();
  standstill_.reset();
  last_sample_.reset();
  unsettled_samples_left_ = restart_settle_samples_;
  at_rest_since_restart_ = true;
}

void DevicePipeline::set_calibration(const signal::NormalizationStats& stats) {
  preprocessor_.set_normalization(stats);
  calibration_ = stats;
  online_.reset();
}

void DevicePipeline::start_online_calibration() { online_.emplace(); }

void DevicePipeline::set_mode_is_level(std::optional<bool> level) {
  if (level != mode_is_level_) {
    settled_samples_ = 0;
  }
  mode_is_level_ = level;
}

double DevicePipeline::online_calibration_progress() const {
  if (!online_) {
    return calibration_ ? 1.0 : 0.0;
  }
  return static_cast<double>(online_->count()) / static_cast<double>(online_samples_needed_);
}

signal::PreprocessStatus DevicePipeline::feed(const signal::SagittalSample& sample) {
  const signal::PreprocessStatus status = preprocessor_.step(sample);
  if (status != signal::PreprocessStatus::InvalidInput) {
    last_sample_ = sample;
  }
  return status;
}

void DevicePipeline::bridge_gap(const signal::SagittalSample& next, std::uint32_t missing) {
  const signal::SagittalSample before = *last_sample_;  // a copy: feed() moves last_sample_ on
  for (std::uint32_t k = 1; k <= missing; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(missing + 1);
    const signal::SagittalSample between{before.acc_long_mps2 + t * (next.acc_long_mps2 - before.acc_long_mps2),
                                         before.acc_ap_mps2 + t * (next.acc_ap_mps2 - before.acc_ap_mps2),
                                         before.gyro_ml_radps + t * (next.gyro_ml_radps - before.gyro_ml_radps)};
    feed(between);
    standstill_.step(between.gyro_ml_radps);
  }
}

bool InputLimits::contains(const signal::SagittalSample& sample) const {
  return std::abs(sample.acc_long_mps2) <= acc_limit_mps2 && std::abs(sample.acc_ap_mps2) <= acc_limit_mps2 &&
         std::abs(sample.gyro_ml_radps) <= gyro_limit_radps;
}

void InputLimits::validate() const {
  if (!(acc_limit_mps2 > 0.0 && acc_limit_mps2 <= 64.0 * 9.80665)) {
    throw std::invalid_argument("acc_limit_mps2: must be in (0, 64 g]");
  }
  if (!(gyro_limit_radps > 0.0 && gyro_limit_radps <= 100.0)) {
    throw std::invalid_argument("gyro_limit_radps: must be in (0, 100]");
  }
}

DevicePipeline::SignalStep DevicePipeline::advance(const DeviceInput& input, DeviceCounters& counters,
                                                   DeviceStepResult& result) {
  SignalStep step;
  const SequenceStep seq = sequence_.next(input.seq);
  if (seq.kind == SequenceStep::Kind::Duplicate) {
    ++counters.duplicates;
    step.duplicate = true;
    return step;
  }
  signal::SagittalSample sample = input.sample;
  // Flagged, NaN, infinite or beyond the sensor's range: not a measurement.
  // As NaN, the preprocessor rejects it and restarts its window.
  if (input.flagged_invalid || !config_.input_limits.contains(sample)) {
    sample.gyro_ml_radps = std::numeric_limits<double>::quiet_NaN();
  }
  step.usable = sample.is_finite();
  if (seq.kind == SequenceStep::Kind::Gap) {
    ++counters.gaps;
    counters.missing_samples += seq.missing;
    result.missing_before = seq.missing;
    if (step.usable && last_sample_ && seq.missing <= config_.max_bridged_gap_samples) {
      bridge_gap(sample, seq.missing);
      counters.bridged_samples += seq.missing;
      result.gap_bridged = true;
    } else {
      restart_window();
      ++counters.window_restarts;
    }
  } else if (seq.kind == SequenceStep::Kind::Restart) {
    restart_window();
    ++counters.window_restarts;
  }
  if (!step.usable) {
    ++counters.invalid_samples;
    feed(sample);  // the preprocessor rejects it and restarts its window
    return step;
  }
  step.status = feed(sample);
  step.standing = standstill_.step(sample.gyro_ml_radps);
  if (std::abs(sample.gyro_ml_radps) >= config_.standstill.gyro_threshold_radps) {
    at_rest_since_restart_ = false;
  }
  unsettled_samples_left_ = step.standing && at_rest_since_restart_
                                ? 0
                                : unsettled_samples_left_ - std::min<std::size_t>(unsettled_samples_left_, 1);
  return step;
}

DeviceStepResult DevicePipeline::step(const DeviceInput& input) {
  ++counters_.samples;
  DeviceStepResult result;
  const SignalStep signal = advance(input, counters_, result);
  if (signal.duplicate) {
    result.readiness = Readiness::Fault;
    return result;
  }
  remember(input);
  if (!signal.usable) {
    result.readiness = Readiness::Fault;
    return result;
  }
  swing_direction_.step(input.sample.gyro_ml_radps);
  accumulate_calibration(signal.standing, result);
  if (signal.status == signal::PreprocessStatus::Uncalibrated || online_) {
    result.readiness = Readiness::Calibrating;
  } else if (signal.status != signal::PreprocessStatus::WindowReady) {
    result.readiness = Readiness::InputGap;
  } else if (unsettled_samples_left_ > 0) {
    result.window_ready = true;  // estimates are computed, but not valid yet
    result.readiness = Readiness::InputGap;
  } else {
    result.window_ready = true;
    result.readiness = signal.standing ? Readiness::NotWalking : walking_readiness(result);
  }
  return result;
}

void DevicePipeline::remember(const DeviceInput& input) {
  recent_[recent_next_] = input;
  recent_next_ = (recent_next_ + 1) % kRecentInputs;
  recent_count_ = std::min(recent_count_ + 1, kRecentInputs);
}

namespace {
// a comes before b in a 32-bit counter that wraps around.
bool seq_before(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) < 0; }
}  // namespace

std::size_t DevicePipeline::warm_start(std::span<const DeviceInput> history) {
  if (!settling() || recent_count_ == 0) {
    return 0;
  }
  const auto held = [this](std::size_t k) -> const DeviceInput& {  // k = 0: the oldest held
    return recent_[(recent_next_ + kRecentInputs - recent_count_ + k) % kRecentInputs];
  };
  const std::uint32_t newest = held(recent_count_ - 1).seq;
  std::size_t from_history = 0;  // history[0, from_history) goes up to the newest held sample
  while (from_history < history.size() && !seq_before(newest, history[from_history].seq)) {
    ++from_history;
  }
  if (from_history == 0) {
    return 0;
  }
  // The held samples the history does not have yet (it was sent a moment ago) follow it.
  const std::uint32_t history_end = history[from_history - 1].seq;
  std::size_t first_held = 0;
  while (first_held < recent_count_ && !seq_before(history_end, held(first_held).seq)) {
    ++first_held;
  }
  if (first_held < recent_count_ && held(first_held).seq != history_end + 1) {
    return 0;  // the history ends before the held samples begin: it would leave a hole
  }
  preprocessor_.reset();
  standstill_.reset();
  last_sample_.reset();
  sequence_.restart();
  unsettled_samples_left_ = restart_settle_samples_;
  at_rest_since_restart_ = true;
  DeviceCounters replay_counters;  // the live counters counted these samples, or the bridge did
  DeviceStepResult replay_result;
  for (const DeviceInput& input : history.first(from_history)) {
    advance(input, replay_counters, replay_result);
  }
  for (std::size_t k = first_held; k < recent_count_; ++k) {
    advance(held(k), replay_counters, replay_result);
  }
  return from_history + (recent_count_ - first_held);
}

void DevicePipeline::accumulate_calibration(bool standing, DeviceStepResult& result) {
  settled_samples_ = standing ? 0 : settled_samples_ + 1;
  if (!online_ || mode_is_level_ == false || !preprocessor_.last_features() ||
      settled_samples_ <= config_.online_calibration_settle_samples) {
    return;
  }
  online_->add(*preprocessor_.last_features());
  if (online_->count() < online_samples_needed_) {
    return;
  }
  try {
    set_calibration(online_->finish(online_samples_needed_));
    result.calibration_completed = true;
  } catch (const signal::NormalizationError& e) {
    calibration_error_ = e.what();
    online_.emplace();  // a dead channel or no movement: start over, stay Calibrating
  }
}

}  // namespace gaitdds::core::online
