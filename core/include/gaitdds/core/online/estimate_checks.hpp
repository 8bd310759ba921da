#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace gaitdds::core::online {

// The checks that make an estimate safe to act on, as bits. They are the
// same bits as the downlink's invalid reasons (docs/mcu-protocol.md) and
// the IDL's ESTIMATE_CHECK_* constants, so a failure found in a service
// reaches the MCU under its own name.
namespace estimate_check {
inline constexpr std::uint16_t kNotFinite = 0x0080;        // a value is NaN or infinite
inline constexpr std::uint16_t kPhaseOutOfRange = 0x0100;  // phase outside [0, 100) or not the vector's angle
inline constexpr std::uint16_t kSlopeOutOfRange = 0x0200;  // |slope| above the physical bound
inline constexpr std::uint16_t kModeOutOfRange = 0x0400;   // not LW/SA/SD, probabilities not a distribution,
                                                           // or the mode is not their argmax
inline constexpr std::uint16_t kLowConfidence = 0x0800;    // phase vector norm outside its bounds, or the
                                                           // top probability below the threshold
inline constexpr std::uint16_t kAll =
    kNotFinite | kPhaseOutOfRange | kSlopeOutOfRange | kModeOutOfRange | kLowConfidence;
// The slope's sign contradicts the mode (mode_slope_disagreement). Set by
// the downlink gate, the only place that has both halves of an answer.
inline constexpr std::uint16_t kModeSlopeDisagree = 0x4000;
}  // namespace estimate_check

// What a safe estimate must satisfy (docs/safety.md). The defaults hold
// with margin for every steady-gait answer of the shipped and the real-data
// models; the bounds on them are checked when a configuration is loaded.
struct EstimateBounds {
  // The phase vector (phase_x, phase_y) is the network's (cos, sin) of the
  // phase: a norm near 0 means it does not know where in the stride it is.
  double phase_vector_norm_min = 0.5;
  double phase_vector_norm_max = 1.5;
  double slope_limit_deg = 50.0;            // steeper than any stair (building codes: at most 42°)
  double probability_sum_tolerance = 1e-3;  // |Σp − 1|
  double min_top_probability = 0.5;         // of three classes; 1/3 would be a guess
  // Mode and slope disagree when stair ascent comes with a slope below
  // −disagreement_slope_deg, descent with one above +disagreement_slope_deg,
  // or level walking with |slope| above level_walking_max_slope_deg.
  double disagreement_slope_deg = 5.0;
  double level_walking_max_slope_deg = 10.0;

  // Throws std::invalid_argument naming the bound that is not sane.
  void validate() const;
};

struct PhaseEstimateValues {
  double phase_percent = 0.0;
  double phase_x = 0.0;
  double phase_y = 0.0;
  double slope_deg = 0.0;
};

struct ModeEstimateValues {
  int mode = 0;  // 0 LW, 1 SA, 2 SD (LocomotionMode)
  std::array<double, 3> probabilities{};
};

// How often each bit of a 16-bit reason mask was set: index i counts 1 << i.
// The services' refused estimates, the gate's invalid frames and the
// offline check rates all count with it.
class ReasonCounts {
 public:
  void add(std::uint16_t bits) {
    for (std::size_t bit = 0; bit < counts_.size(); ++bit) {
      if ((bits & (1U << bit)) != 0) {
        ++counts_[bit];
      }
    }
  }
  void merge(const std::array<std::uint64_t, 16>& other) {
    for (std::size_t bit = 0; bit < counts_.size(); ++bit) {
      counts_[bit] += other[bit];
    }
  }
  [[nodiscard]] const std::array<std::uint64_t, 16>& counts() const { return counts_; }

 private:
  std::array<std::uint64_t, 16> counts_{};
};

// "not finite, low confidence": the checks named by `failed` bits.
[[nodiscard]] std::string describe_failed_checks(std::uint16_t failed);

// The estimate_check bits the values fail; 0 when safe.
[[nodiscard]] std::uint16_t check_phase_estimate(const PhaseEstimateValues& values, const EstimateBounds& bounds);
[[nodiscard]] std::uint16_t check_mode_estimate(const ModeEstimateValues& values, const EstimateBounds& bounds);

// How the estimator's slope contradicts the classifier's mode, if it does.
enum class ModeSlopeDisagreement { kNone, kAscentWithDownSlope, kDescentWithUpSlope, kLevelWithSlope };
[[nodiscard]] ModeSlopeDisagreement mode_slope_disagreement(int mode, double slope_deg, const EstimateBounds& bounds);

}  // namespace gaitdds::core::online
