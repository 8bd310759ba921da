#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "gaitdds/sensor_bridge/downlink_gate.hpp"

using namespace gaitdds::sensor_bridge;
using namespace gaitdds::mcu_link;

namespace {

constexpr std::int64_t kMs = 1'000'000;

class DownlinkGateTest : public ::testing::Test {
 protected:
  DownlinkTiming timing() const {
    DownlinkTiming t;
    t.deadline = std::chrono::milliseconds(10);
    t.max_age = std::chrono::milliseconds(30);
    t.invalid_repeat = std::chrono::milliseconds(5);
    return t;
  }
  DownlinkGate gate_{3, timing(), gaitdds::core::online::EstimateBounds{}, 0};

  // 42.5 % of the stride, with the phase vector that stands for it.
  static PhasePart phase(std::uint32_t seq, bool valid = true) {
    const double angle = 2.0 * std::numbers::pi * 0.425;
    return {seq, valid, {42.5, std::cos(angle), std::sin(angle), 1.5}, 0};
  }
  static ModePart mode(std::uint32_t seq, bool valid = true) { return {seq, valid, {1, {0.1, 0.8, 0.1}}, 0}; }

  // The frame for sample `seq` from these halves, both marked valid.
  std::optional<EstimateMessage> answer(std::uint32_t seq, const PhasePart& p, const ModePart& m) {
    gate_.sample_received(seq, static_cast<std::int64_t>(seq) * 5 * kMs, {});
    (void)gate_.on_phase(p, static_cast<std::int64_t>(seq) * 5 * kMs + kMs);
    return gate_.on_mode(m, static_cast<std::int64_t>(seq) * 5 * kMs + kMs);
  }
};

}  // namespace

TEST_F(DownlinkGateTest, OneValidFrameOncePhaseAndModeOfTheSameSampleArrived) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(7, 100 * kMs, {});
  EXPECT_FALSE(gate_.on_phase(phase(7), 100 * kMs + 300'000).has_value());
  const auto frame = gate_.on_mode(mode(7), 100 * kMs + 400'000);
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->valid, 1);
  EXPECT_EQ(frame->invalid_reasons, 0);
  EXPECT_EQ(frame->device_index, 3);
  EXPECT_EQ(frame->source_seq, 7U);
  EXPECT_FLOAT_EQ(frame->phase_percent, 42.5F);
  EXPECT_EQ(frame->mode, 1);
  EXPECT_EQ(frame->age_us, 400U);
  // A repeated estimate for the same sample does not produce a second frame.
  EXPECT_FALSE(gate_.on_phase(phase(7), 100 * kMs + 500'000).has_value());
  EXPECT_FALSE(gate_.on_mode(mode(7), 100 * kMs + 500'000).has_value());
  EXPECT_EQ(gate_.valid_sent(), 1U);
}

TEST_F(DownlinkGateTest, HalvesArrivingInAnyOrderAreMatchedBySample) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(1, 0, {});
  gate_.sample_received(2, 5 * kMs, {});
  EXPECT_FALSE(gate_.on_phase(phase(1), kMs));
  EXPECT_FALSE(gate_.on_phase(phase(2), 6 * kMs));  // the classifier is one sample behind
  auto f = gate_.on_mode(mode(1), 6 * kMs);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->source_seq, 1U);
  EXPECT_EQ(f->valid, 1);
  f = gate_.on_mode(mode(2), 7 * kMs);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->source_seq, 2U);
  EXPECT_EQ(f->valid, 1);
}

TEST_F(DownlinkGateTest, AnAnswerCompletedAfterANewerOneIsSuperseded) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(1, 0, {});
  gate_.sample_received(2, 5 * kMs, {});
  gate_.on_phase(phase(1), 6 * kMs);
  gate_.on_phase(phase(2), 6 * kMs);
  ASSERT_EQ(gate_.on_mode(mode(2), 7 * kMs)->valid, 1);
  const auto late = gate_.on_mode(mode(1), 7 * kMs);  // sample 1 is answered, but must not be acted on
  ASSERT_TRUE(late.has_value());
  EXPECT_EQ(late->source_seq, 1U);
  EXPECT_EQ(late->valid, 0);
  EXPECT_EQ(late->invalid_reasons, kInvalidSuperseded);
}

TEST_F(DownlinkGateTest, NotValidStatusStaleSampleLostPublisherAndFlaggedInputAreInvalid) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(1, 0, {});
  gate_.on_phase(phase(1, false), kMs);
  auto f = gate_.on_mode(mode(1), kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->valid, 0);
  EXPECT_EQ(f->invalid_reasons, kInvalidStatusNotValid);

  gate_.sample_received(2, 10 * kMs, {});
  gate_.on_phase(phase(2), 41 * kMs);
  f = gate_.on_mode(mode(2), 41 * kMs);  // 31 ms after its sample: older than max_age
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidEstimateTooOld);

  gate_.sample_received(3, 45 * kMs, {.input_fault = true});
  gate_.on_phase(phase(3), 46 * kMs);
  f = gate_.on_mode(mode(3), 46 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidInputFault);

  gate_.set_publishers_alive(false);
  gate_.sample_received(4, 50 * kMs, {});
  gate_.on_phase(phase(4), 51 * kMs);
  f = gate_.on_mode(mode(4), 51 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidPublisherUntrusted);

  gate_.set_publishers_alive(true);
  gate_.set_publisher_alarm(true);  // a second writer for this device
  gate_.sample_received(5, 55 * kMs, {});
  gate_.on_phase(phase(5), 56 * kMs);
  f = gate_.on_mode(mode(5), 56 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidPublisherUntrusted);
}

TEST_F(DownlinkGateTest, AnEstimateForASampleNeverReceivedIsDroppedAndChangesNothing) {
  gate_.set_publishers_alive(true);
  ASSERT_TRUE(answer(10, phase(10), mode(10)));
  // A forged pair one million samples ahead: no frame, counted...
  EXPECT_FALSE(gate_.on_phase(phase(1'000'010), 51 * kMs).has_value());
  EXPECT_FALSE(gate_.on_mode(mode(1'000'010), 51 * kMs).has_value());
  EXPECT_EQ(gate_.unknown_sample_estimates(), 2U);
  // ...and the real answers that follow are neither superseded nor disturbed.
  for (std::uint32_t seq = 11; seq < 50; ++seq) {
    const auto f = answer(seq, phase(seq), mode(seq));
    ASSERT_TRUE(f);
    EXPECT_EQ(f->valid, 1) << "seq " << seq << ": " << describe_invalid_reasons(f->invalid_reasons);
  }
  EXPECT_EQ(gate_.invalid_sent(), 0U);
}

TEST_F(DownlinkGateTest, ThePublisherAlarmMakesTheWatchdogSayInvalidAtOnce) {
  gate_.set_publishers_alive(true);
  ASSERT_TRUE(answer(1, phase(1), mode(1)));
  gate_.set_publisher_alarm(true);
  const auto f = gate_.on_tick(6 * kMs);  // before the deadline
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidPublisherUntrusted);
}

TEST_F(DownlinkGateTest, TheWatchdogSaysInvalidWhenEstimatesStopAndRepeatsIt) {
  gate_.set_publishers_alive(true);
  // Nothing ever arrived: after the deadline, "no estimate yet".
  EXPECT_FALSE(gate_.on_tick(9 * kMs));
  auto f = gate_.on_tick(11 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->valid, 0);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidNoEstimateYet);

  gate_.sample_received(5, 20 * kMs, {});
  gate_.on_phase(phase(5), 20 * kMs);
  ASSERT_TRUE(gate_.on_mode(mode(5), 20 * kMs));
  EXPECT_FALSE(gate_.on_tick(25 * kMs));
  EXPECT_FALSE(gate_.on_tick(30 * kMs));  // exactly at the deadline: still in time
  f = gate_.on_tick(30 * kMs + 1);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidEstimateLate);
  EXPECT_EQ(f->source_seq, 5U);
  EXPECT_FALSE(gate_.on_tick(33 * kMs));  // repeated every 5 ms, not every tick
  EXPECT_TRUE(gate_.on_tick(35 * kMs + 1));
}

TEST_F(DownlinkGateTest, BeforeTheFirstEstimateNoPublisherIsCalledLost) {
  EXPECT_FALSE(gate_.on_tick(9 * kMs));  // nobody followed yet, and not late yet
  auto f = gate_.on_tick(11 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidNoEstimateYet);
  gate_.set_publisher_alarm(true);
  f = gate_.on_tick(17 * kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidNoEstimateYet | kInvalidPublisherUntrusted);
}

TEST_F(DownlinkGateTest, LostLivelinessIsReportedAtOnceEvenBeforeTheDeadline) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(1, 0, {});
  gate_.on_phase(phase(1), 0);
  ASSERT_TRUE(gate_.on_mode(mode(1), 0));
  gate_.set_publishers_alive(false);
  const auto f = gate_.on_tick(kMs);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->invalid_reasons, kInvalidWatchdog | kInvalidPublisherUntrusted);
}

TEST_F(DownlinkGateTest, AfterAnMcuResetLowSequenceNumbersAreNewAgain) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(5000, 0, {});
  gate_.on_phase(phase(5000), kMs);
  ASSERT_EQ(gate_.on_mode(mode(5000), kMs)->valid, 1);
  gate_.restart_sequence();
  gate_.sample_received(0, 2 * kMs, {});
  gate_.on_phase(phase(0), 3 * kMs);
  const auto f = gate_.on_mode(mode(0), 3 * kMs);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->valid, 1);
}

TEST_F(DownlinkGateTest, AValidClaimWithImplausibleValuesGoesDownInvalidNamingTheCheck) {
  gate_.set_publishers_alive(true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto reasons_of = [&](std::uint32_t seq, PhasePart p, ModePart m) {
    p.source_seq = m.source_seq = seq;
    const auto frame = answer(seq, p, m);
    EXPECT_TRUE(frame.has_value());
    EXPECT_EQ(frame->valid, 0) << "sample " << seq;
    return frame->invalid_reasons;
  };
  PhasePart p = phase(0);
  ModePart m = mode(0);
  EXPECT_EQ(answer(1, phase(1), mode(1))->valid, 1) << "the plausible pair is valid";

  p = phase(0);
  p.values.slope_deg = nan;
  EXPECT_EQ(reasons_of(2, p, m), kInvalidNotFinite);
  p = phase(0);
  p.values.phase_percent = 150.0;
  EXPECT_EQ(reasons_of(3, p, m), kInvalidPhaseOutOfRange);
  p = phase(0);
  p.values.phase_percent = 10.0;  // not the vector's angle (42.5 %)
  EXPECT_EQ(reasons_of(4, p, m), kInvalidPhaseOutOfRange);
  p = phase(0);
  p.values.phase_x *= 0.1;  // same angle, norm 0.1: the network does not know
  p.values.phase_y *= 0.1;
  EXPECT_EQ(reasons_of(5, p, m), kInvalidLowConfidence);
  p = phase(0);
  p.values.slope_deg = 80.0;
  EXPECT_EQ(reasons_of(6, p, m), kInvalidSlopeOutOfRange);

  p = phase(0);
  m = mode(0);
  m.values.mode = 7;
  EXPECT_EQ(reasons_of(7, p, m), kInvalidModeOutOfRange);
  m = mode(0);
  m.values.probabilities = {0.2, 0.8, 0.2};  // sums to 1.2
  EXPECT_EQ(reasons_of(8, p, m), kInvalidModeOutOfRange);
  m = mode(0);
  m.values.mode = 0;  // not the argmax
  EXPECT_EQ(reasons_of(9, p, m), kInvalidModeOutOfRange);
  m = mode(0);
  m.values.probabilities = {0.3, 0.4, 0.3};
  EXPECT_EQ(reasons_of(10, p, m), kInvalidLowConfidence);
  m = mode(0);
  m.values.probabilities = {nan, 0.8, 0.1};
  EXPECT_EQ(reasons_of(11, p, m), kInvalidNotFinite);

  EXPECT_EQ(gate_.invalid_by_reason()[7], 2U);   // kInvalidNotFinite = bit 7
  EXPECT_EQ(gate_.invalid_by_reason()[11], 2U);  // kInvalidLowConfidence = bit 11
}

TEST_F(DownlinkGateTest, WhatAServiceFoundTravelsToTheMcuAndANotValidHalfIsNotCheckedAgain) {
  gate_.set_publishers_alive(true);
  PhasePart p = phase(1, false);
  p.failed_checks = kInvalidLowConfidence;
  p.values = {std::nan(""), std::nan(""), std::nan(""), std::nan("")};  // what an IMPLAUSIBLE estimate may carry
  const auto frame = answer(1, p, mode(1));
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->valid, 0);
  EXPECT_EQ(frame->invalid_reasons, kInvalidStatusNotValid | kInvalidLowConfidence);
}

TEST_F(DownlinkGateTest, ASaturatedSampleInvalidatesTheAnswersWhoseWindowHoldsIt) {
  gate_.set_publishers_alive(true);
  const auto answer_with = [&](std::uint32_t seq, const SampleCondition& condition) {
    gate_.sample_received(seq, static_cast<std::int64_t>(seq) * 5 * kMs, condition);
    (void)gate_.on_phase(phase(seq), static_cast<std::int64_t>(seq) * 5 * kMs + kMs);
    return gate_.on_mode(mode(seq), static_cast<std::int64_t>(seq) * 5 * kMs + kMs)->invalid_reasons;
  };
  EXPECT_EQ(answer_with(100, {}), 0);
  EXPECT_EQ(answer_with(101, {.saturated = true}), kInvalidSaturated);
  for (std::uint32_t seq = 102; seq < 161; ++seq) {
    EXPECT_EQ(answer_with(seq, {}), kInvalidSaturated) << "sample 101 is in the 60-sample window of " << seq;
  }
  EXPECT_EQ(answer_with(161, {}), 0) << "the window of 161 starts at 102";
}

TEST_F(DownlinkGateTest, ASampleTakenAtAnotherRateThanTheModelsIsNeverValid) {
  gate_.set_publishers_alive(true);
  gate_.sample_received(5, 25 * kMs, {.rate_ok = false});
  (void)gate_.on_phase(phase(5), 26 * kMs);
  const auto frame = gate_.on_mode(mode(5), 26 * kMs);
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->valid, 0);
  EXPECT_EQ(frame->invalid_reasons, kInvalidSampleRate);
}

TEST_F(DownlinkGateTest, ASlopeThatContradictsTheModeMakesTheFrameInvalid) {
  gate_.set_publishers_alive(true);
  const auto reasons_of = [&](std::uint32_t seq, int mode_index, double slope_deg) {
    PhasePart p = phase(seq);
    p.values.slope_deg = slope_deg;
    ModePart m = mode(seq);
    m.values.mode = mode_index;
    m.values.probabilities = {0.1, 0.1, 0.1};
    m.values.probabilities[static_cast<std::size_t>(mode_index)] = 0.8;
    return answer(seq, p, m)->invalid_reasons;
  };
  EXPECT_EQ(reasons_of(1, 1, -4.0), 0) << "ascent, slightly negative: within the margin";
  EXPECT_EQ(reasons_of(2, 1, -6.0), kInvalidModeSlopeDisagree);
  EXPECT_EQ(reasons_of(3, 2, 6.0), kInvalidModeSlopeDisagree);
  EXPECT_EQ(reasons_of(4, 2, -30.0), 0);
  EXPECT_EQ(reasons_of(5, 0, 9.0), 0);
  EXPECT_EQ(reasons_of(6, 0, -11.0), kInvalidModeSlopeDisagree);
  EXPECT_EQ(gate_.invalid_by_reason()[14], 3U);  // kInvalidModeSlopeDisagree = bit 14
}
