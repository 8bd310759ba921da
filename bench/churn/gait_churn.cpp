// gait-churn: devices that come and go (bench/churn/run.sh). Publishes
// gait/imu as a sensor bridge would for --devices distinct devices, at most
// --concurrent at a time: each streams --device-s seconds of the recording at
// 200 Hz and then vanishes (its gait/imu instance unregistered, as a bridge
// that gives a device up). Reads gait/phase and gait/mode and prints, per
// block of devices, how many got valid answers of both, then one summary
//   churn: N devices, N answered valid (phase and mode), N without, N write failures
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds;
namespace topics = service::topics;
namespace profiles = service::profiles;
namespace fdds = eprosima::fastdds::dds;

constexpr std::int64_t kSamplePeriodNs = 5'000'000;  // 200 Hz

struct Options {
  std::string profiles_file;
  int domain_id = 0;
  std::string recording;
  int devices = 1000;
  int concurrent = 16;
  double device_s = 10.0;
  int report_every = 100;  // devices per printed line
};

std::string device_id(int k) {
  char id[16];
  std::snprintf(id, sizeof id, "churn%04d", k);
  return id;
}

// Which devices got a valid gait/phase and a valid gait/mode.
class AnswerTally {
 public:
  explicit AnswerTally(int devices) : phase_(static_cast<std::size_t>(devices)), mode_(phase_.size()) {}

  void on_phase(const msg::GaitPhaseEstimate& e) { mark(phase_, e.device_id().to_string(), e.status()); }
  void on_mode(const msg::ModeEstimate& e) { mark(mode_, e.device_id().to_string(), e.status()); }
  [[nodiscard]] bool answered(int k) {
    std::lock_guard lock(mutex_);
    return phase_[static_cast<std::size_t>(k)] > 0 && mode_[static_cast<std::size_t>(k)] > 0;
  }
  // "churn0042 (0 valid phase, 812 valid mode)"
  [[nodiscard]] std::string describe(int k) {
    std::lock_guard lock(mutex_);
    return device_id(k) + " (" + std::to_string(phase_[static_cast<std::size_t>(k)]) + " valid phase, " +
           std::to_string(mode_[static_cast<std::size_t>(k)]) + " valid mode)";
  }

 private:
  void mark(std::vector<std::uint32_t>& valid, const std::string& id, msg::EstimateStatus status) {
    int k = -1;
    if (status != msg::ESTIMATE_VALID || std::sscanf(id.c_str(), "churn%d", &k) != 1 || k < 0 ||
        static_cast<std::size_t>(k) >= valid.size()) {
      return;
    }
    std::lock_guard lock(mutex_);
    ++valid[static_cast<std::size_t>(k)];
  }

  std::mutex mutex_;
  std::vector<std::uint32_t> phase_, mode_;
};

struct ActiveDevice {
  int index = 0;
  std::size_t next_row = 0;
};

int run(const Options& o, service::ShutdownSignal& shutdown) {
  const offline::formats::Recording walk = offline::formats::read_recording(o.recording);
  const auto rows_per_device = static_cast<std::size_t>(std::llround(o.device_s * 200.0));
  if (walk.size() < rows_per_device) {
    std::fprintf(stderr, "gait-churn: %s: %zu rows, --device-s %.1f needs %zu\n", o.recording.c_str(), walk.size(),
                 o.device_s, rows_per_device);
    return tools::kExitBadInput;
  }
  service::load_qos_profiles(o.profiles_file);
  service::DdsOptions dds;
  dds.profiles_file = o.profiles_file;
  dds.domain_id = o.domain_id;
  dds.participant_name = "gait-churn";
  service::DdsSession session(dds);
  AnswerTally tally(o.devices);
  service::TypedReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase_reader(
      session, topics::kPhase, profiles::kEstimateReader,
      {.on_sample = [&](const msg::GaitPhaseEstimate& e, const fdds::SampleInfo&) { tally.on_phase(e); },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  service::TypedReader<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode_reader(
      session, topics::kMode, profiles::kEstimateReader,
      {.on_sample = [&](const msg::ModeEstimate& e, const fdds::SampleInfo&) { tally.on_mode(e); },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  service::TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType> imu_writer(session, topics::kImu,
                                                                            profiles::kImuWriter);
  while (imu_writer.counters().matched_readers.load() < 2 && !shutdown.wait_for(std::chrono::milliseconds(50))) {
  }
  std::printf("gait-churn: %d devices, %d at a time, %.1f s each\n", o.devices, o.concurrent, o.device_s);
  std::fflush(stdout);

  // Device k starts at tick k * rows_per_device / concurrent: a steady
  // `concurrent` devices, one leaving as the next arrives.
  const double ticks_between_starts = static_cast<double>(rows_per_device) / o.concurrent;
  std::deque<ActiveDevice> active;
  int started = 0, finished = 0, reported = 0, answered = 0;
  std::int64_t next_tick_ns = service::monotonic_ns();
  for (std::int64_t tick = 0; finished < o.devices && !shutdown.requested(); ++tick) {
    while (started < o.devices && static_cast<double>(tick) >= started * ticks_between_starts) {
      active.push_back({started++, 0});
    }
    for (ActiveDevice& device : active) {
      const std::size_t row = device.next_row++;
      msg::ImuSample sample;
      sample.device_id(device_id(device.index));
      sample.seq(static_cast<std::uint32_t>(row));
      sample.mcu_time_us(static_cast<std::uint64_t>(std::llround(walk.time_s[row] * 1e6)));
      sample.host_time_ns(service::realtime_ns());
      sample.acc_mps2(walk.acc_mps2[row]);
      sample.gyro_radps(walk.gyro_radps[row]);
      (void)imu_writer.write(sample);
    }
    while (!active.empty() && active.front().next_row == rows_per_device) {
      msg::ImuSample key;
      key.device_id(device_id(active.front().index));
      (void)imu_writer.unregister(key);
      active.pop_front();
      ++finished;
    }
    // A block is reported once `concurrent` more devices have left after
    // it; the last ones a second after the end, for their last answers.
    if (finished == o.devices) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    while (reported + o.report_every <= finished - o.concurrent || (finished == o.devices && reported < finished)) {
      const int block_end = std::min(reported + o.report_every, o.devices);
      int block_answered = 0;
      std::string without;
      for (int k = reported; k < block_end; ++k) {
        if (tally.answered(k)) {
          ++block_answered;
        } else {
          without += (without.empty() ? "; without: " : ", ") + tally.describe(k);
        }
      }
      std::printf("devices %d..%d: %d of %d answered valid%s\n", reported, block_end - 1, block_answered,
                  block_end - reported, without.c_str());
      std::fflush(stdout);
      answered += block_answered;
      reported = block_end;
    }
    next_tick_ns += kSamplePeriodNs;
    const std::int64_t sleep_ns = next_tick_ns - service::monotonic_ns();
    if (sleep_ns > 0) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(sleep_ns));
    }
  }
  std::printf("churn: %d devices, %d answered valid (phase and mode), %d without, %llu write failures\n", finished,
              answered, reported - answered,
              static_cast<unsigned long long>(imu_writer.counters().write_failures.load()));
  return finished == o.devices ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  service::ShutdownSignal shutdown;
  CLI::App app{"gait-churn: devices that appear, stream and vanish, for bench/churn/run.sh"};
  Options o;
  app.add_option("--profiles-file", o.profiles_file, "Fast DDS XML profiles (deploy/qos/gaitdds_profiles.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain_id, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--recording", o.recording, "the walk every device streams (gait-sim CSV)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--devices", o.devices, "devices in all")->capture_default_str()->check(CLI::Range(1, 9999));
  app.add_option("--concurrent", o.concurrent, "devices streaming at a time")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  app.add_option("--device-s", o.device_s, "seconds each device streams")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--report-every", o.report_every, "devices per printed line")
      ->capture_default_str()
      ->check(CLI::Range(1, 9999));
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    return run(o, shutdown);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-churn: %s\n", e.what());
    return 2;
  }
}
