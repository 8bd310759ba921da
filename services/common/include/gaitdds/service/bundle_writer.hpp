#pragma once

#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>

#include "gaitdds/service/batch_elements.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/periodic_task.hpp"
#include "gaitdds/service/rate_limited_log.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_writer.hpp"

namespace gaitdds::service {

// How long a sample waits in a bundle at most while its stream goes on.
inline constexpr std::chrono::milliseconds kBundlePeriod{50};

// Every sample of a per-sample stream (gait/imu, gait/contact, gait/phase, gait/mode) once
// more, collected into bundles on the stream's bundle topic, for observers
// that need every sample but not at once: the recorder. The control path's
// writer then sends each sample to its control readers alone, and the
// observer costs it one message per bundle (docs/topics.md#bundles).
// A bundle leaves when it is full, when a sample comes and the bundle's
// oldest is `period` old, or, once the stream stops, from a timer within
// two periods. add() is thread-safe; it is called after the sample's own write.
template <typename Batch, typename BatchPubSubType>
class BundleWriter {
 public:
  using Element = typename std::decay_t<decltype(batch_elements(std::declval<Batch&>()))>::value_type;

  BundleWriter(DdsSession& session, const std::string& topic, std::chrono::milliseconds period = kBundlePeriod)
      : topic_(topic),
        writer_(session, topic, profiles::kBundleWriter),
        period_ns_(std::chrono::duration_cast<std::chrono::nanoseconds>(period).count()),
        flusher_(period, [this] { flush_if_older_than(period_ns_); }) {
    batch_elements(pending_).reserve(msg::SAMPLE_BATCH_MAX_SAMPLES);
  }
  ~BundleWriter() {
    flusher_.stop();
    flush();
  }
  BundleWriter(const BundleWriter&) = delete;
  BundleWriter& operator=(const BundleWriter&) = delete;

  void add(const Element& element) {
    const std::int64_t now_ns = monotonic_ns();
    std::lock_guard lock(mutex_);
    auto& elements = batch_elements(pending_);
    if (elements.empty()) {
      oldest_added_ns_ = now_ns;
    }
    elements.push_back(element);
    if (elements.size() >= msg::SAMPLE_BATCH_MAX_SAMPLES || now_ns - oldest_added_ns_ >= period_ns_) {
      write_pending();
    }
  }

  // Writes what has been collected, however young (at shutdown, before a pause).
  void flush() { flush_if_older_than(0); }

  [[nodiscard]] const WriterCounters& counters() const { return writer_.counters(); }
  [[nodiscard]] fdds::DataWriter& writer() { return writer_.writer(); }
  [[nodiscard]] std::uint64_t samples_written() const {
    std::lock_guard lock(mutex_);
    return samples_written_;
  }

 private:
  void flush_if_older_than(std::int64_t age_ns) {
    const std::int64_t now_ns = monotonic_ns();
    std::lock_guard lock(mutex_);
    if (!batch_elements(pending_).empty() && now_ns - oldest_added_ns_ >= age_ns) {
      write_pending();
    }
  }

  // Under mutex_. Its samples did reach the control path; only the
  // recording misses them, so a refusal is logged, not fatal.
  void write_pending() {
    auto& elements = batch_elements(pending_);
    if (writer_.write(pending_)) {
      samples_written_ += elements.size();
    } else if (std::uint64_t suppressed = 0; refusal_log_.allow(suppressed)) {
      spdlog::warn("{}: Fast DDS refused a bundle of {} samples; the recording misses them ({} bundles so far)", topic_,
                   elements.size(), writer_.counters().write_failures.load());
    }
    elements.clear();
  }

  std::string topic_;
  mutable std::mutex mutex_;
  TypedWriter<Batch, BatchPubSubType> writer_;
  Batch pending_;
  std::int64_t oldest_added_ns_ = 0;
  std::uint64_t samples_written_ = 0;
  RateLimitedLog refusal_log_;
  std::int64_t period_ns_;
  PeriodicTask flusher_;  // last: stopped before anything it touches goes
};

using ImuBundleWriter = BundleWriter<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType>;
using ContactBundleWriter = BundleWriter<msg::ContactSampleBatch, msg::ContactSampleBatchPubSubType>;

}  // namespace gaitdds::service
