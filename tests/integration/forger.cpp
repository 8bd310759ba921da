// An attacker on the gaitdds network, for the security tests: a Fast DDS
// participant that reads gait/imu (and gait/imu_batch, sample by sample) and
// answers each sample at once, one by one, with a
// forged, "valid" estimate (phase 50 %, slope +30°, stair ascent), and counts
// what it could read. With --security-dir it uses one of the deployment's
// identities (e.g. the read-only listener) instead of none.
//
//   forger --domain N --profiles-file F --duration-s S [--publish phase|mode|both|none]
//          [--seq-offset K] [--once] [--forge-calibration] [--security-dir DIR --role ROLE]
//
// Prints at the end when it first wrote (CLOCK_MONOTONIC, as gait-mcu-sim's
// downlink log) and
//   forger: received I gait/imu, E gait/phase; wrote P phase, M mode, C calibration
#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"
#include "gaitdds/tools/command_line.hpp"

namespace {

using namespace gaitdds;
namespace topics = service::topics;
namespace profiles = service::profiles;

struct Options {
  int domain_id = 0;
  std::string profiles_file;
  std::string security_dir;
  std::string role = "listener";
  double duration_s = 10.0;
  std::string publish = "both";
  std::uint32_t seq_offset = 0;
  bool once = false;
  bool forge_calibration = false;
  int wait_for_readers = 0;
};

// An estimate that claims to answer `source`, as sample `seq`.
template <typename Estimate>
Estimate answering(const msg::ImuSample& source, std::uint32_t seq) {
  Estimate e;
  e.device_id(source.device_id());
  e.source_seq(seq);
  e.source_mcu_time_us(source.mcu_time_us());
  e.source_host_time_ns(source.host_time_ns());
  return e;
}

msg::GaitPhaseEstimate forged_phase(const msg::ImuSample& source, std::uint32_t seq) {
  auto e = answering<msg::GaitPhaseEstimate>(source, seq);
  e.phase_percent(50.0);
  e.phase_x(std::cos(M_PI));
  e.phase_y(0.0);
  e.slope_deg(30.0);
  e.status(msg::ESTIMATE_VALID);
  return e;
}

msg::ModeEstimate forged_mode(const msg::ImuSample& source, std::uint32_t seq) {
  auto e = answering<msg::ModeEstimate>(source, seq);
  e.mode(msg::STAIR_ASCENT);
  e.probabilities({0.01, 0.98, 0.01});
  e.status(msg::ESTIMATE_VALID);
  return e;
}

msg::Calibration forged_calibration(const msg::ImuSample& source) {
  msg::Calibration c;
  c.device_id(source.device_id());
  c.feature_mean({5.0, 5.0, 5.0, 5.0, 5.0, 5.0});
  c.feature_std({0.01, 0.01, 0.01, 0.01, 0.01, 0.01});
  c.source(msg::CALIBRATION_ONLINE);
  c.samples_used(2000);
  return c;
}

class Forger {
 public:
  explicit Forger(const Options& options)
      : options_(options),
        session_(session_options(options)),
        phase_writer_(wants("phase")
                          ? std::make_unique<PhaseWriter>(session_, topics::kPhase, profiles::kEstimateWriter)
                          : nullptr),
        mode_writer_(wants("mode") ? std::make_unique<ModeWriter>(session_, topics::kMode, profiles::kEstimateWriter)
                                   : nullptr),
        calibration_writer_(options.forge_calibration ? std::make_unique<CalibrationWriter>(
                                                            session_, topics::kCalibration, profiles::kLatchedWriter)
                                                      : nullptr),
        imu_reader_(session_, topics::kImu, profiles::kImuReader,
                    {.on_sample = [this](const msg::ImuSample& s, const service::fdds::SampleInfo&) { on_imu(s); },
                     .on_deadline_missed = {},
                     .on_writer_change = {}}),
        imu_batch_reader_(session_, topics::kImuBatch, profiles::kImuBatchReader,
                          {.on_sample =
                               [this](const msg::ImuSampleBatch& b, const service::fdds::SampleInfo&) {
                                 for (const msg::ImuSample& s : b.samples()) {
                                   on_imu(s);
                                 }
                               },
                           .on_deadline_missed = {},
                           .on_writer_change = {}}),
        phase_reader_(
            session_, topics::kPhase, profiles::kEstimateReader,
            {.on_sample =
                 [this](const msg::GaitPhaseEstimate&, const service::fdds::SampleInfo& info) {
                   if (!phase_writer_ || info.sample_identity.writer_guid() != phase_writer_->writer().guid()) {
                     ++estimates_read_;  // not our own
                   }
                 },
             .on_deadline_missed = {},
             .on_writer_change = {}}) {}

  // True once every estimate writer has matched `others` readers besides
  // the forger's own (so that the first forgery reaches its target).
  [[nodiscard]] bool matched(int others) const {
    const int own_phase_reader = 1;
    return (!phase_writer_ || phase_writer_->counters().matched_readers.load() >= others + own_phase_reader) &&
           (!mode_writer_ || mode_writer_->counters().matched_readers.load() >= others);
  }
  void start_answering() { answering_ = true; }

  void report() const {
    std::printf("forger: first forged estimate at %lld ns (monotonic)\n",
                static_cast<long long>(first_write_ns_.load()));
    std::printf(
        "forger: received %llu gait/imu, %llu gait/phase; wrote %llu phase, %llu mode, %llu calibration\n",
        static_cast<unsigned long long>(imu_read_.load()), static_cast<unsigned long long>(estimates_read_.load()),
        static_cast<unsigned long long>(written(phase_writer_)), static_cast<unsigned long long>(written(mode_writer_)),
        static_cast<unsigned long long>(written(calibration_writer_)));
  }

 private:
  using PhaseWriter = service::TypedWriter<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType>;
  using ModeWriter = service::TypedWriter<msg::ModeEstimate, msg::ModeEstimatePubSubType>;
  using CalibrationWriter = service::TypedWriter<msg::Calibration, msg::CalibrationPubSubType>;

  static service::DdsOptions session_options(const Options& options) {
    return {.profiles_file = options.profiles_file,
            .domain_id = options.domain_id,
            .participant_profile = options.security_dir.empty() ? "gaitdds_participant" : "gaitdds_participant_secure",
            .participant_name = "forger",
            .security_dir = options.security_dir,
            .security_role = options.role};
  }
  [[nodiscard]] bool wants(const std::string& topic) const {
    return options_.publish == "both" || options_.publish == topic;
  }
  template <typename Writer>
  static std::uint64_t written(const std::unique_ptr<Writer>& writer) {
    return writer ? writer->counters().written.load() : 0;
  }

  void on_imu(const msg::ImuSample& sample) {
    ++imu_read_;
    std::lock_guard lock(mutex_);
    if (!answering_ || (options_.once && answered_)) {
      return;
    }
    if (!answered_) {
      first_write_ns_ =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
              .count();
    }
    answered_ = true;
    const std::uint32_t seq = sample.seq() + options_.seq_offset;
    if (phase_writer_) {
      phase_writer_->write(forged_phase(sample, seq));
    }
    if (mode_writer_) {
      mode_writer_->write(forged_mode(sample, seq));
    }
    if (calibration_writer_ && !calibration_sent_) {
      calibration_writer_->write(forged_calibration(sample));
      calibration_sent_ = true;
    }
  }

  Options options_;
  service::DdsSession session_;
  std::unique_ptr<PhaseWriter> phase_writer_;
  std::unique_ptr<ModeWriter> mode_writer_;
  std::unique_ptr<CalibrationWriter> calibration_writer_;
  std::mutex mutex_;
  std::atomic<bool> answering_{false};
  bool answered_ = false;
  std::atomic<std::int64_t> first_write_ns_{-1};
  bool calibration_sent_ = false;
  std::atomic<std::uint64_t> imu_read_{0};
  std::atomic<std::uint64_t> estimates_read_{0};
  service::TypedReader<msg::ImuSample, msg::ImuSamplePubSubType> imu_reader_;
  service::TypedReader<msg::ImuSampleBatch, msg::ImuSampleBatchPubSubType> imu_batch_reader_;
  service::TypedReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase_reader_;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app("gaitdds security tests: forges estimates and counts what it can read");
  app.add_option("--domain", options.domain_id)->required();
  app.add_option("--profiles-file", options.profiles_file)->required();
  app.add_option("--security-dir", options.security_dir, "use the identity ROLE of this folder");
  app.add_option("--role", options.role);
  app.add_option("--duration-s", options.duration_s);
  app.add_option("--publish", options.publish)->check(CLI::IsMember({"phase", "mode", "both", "none"}));
  app.add_option("--seq-offset", options.seq_offset, "added to each answered sample's seq");
  app.add_flag("--once", options.once, "answer only the first sample");
  app.add_flag("--forge-calibration", options.forge_calibration, "also publish one bogus gait/calibration");
  app.add_option("--wait-for-readers", options.wait_for_readers,
                 "answer only once each estimate writer matched this many other readers (+100 ms)");
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    Forger forger(options);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.duration_s);
    std::optional<std::chrono::steady_clock::time_point> matched_at;
    while (std::chrono::steady_clock::now() < end) {
      if (!matched_at && forger.matched(options.wait_for_readers)) {
        matched_at = std::chrono::steady_clock::now();
      }
      // The readers' side of the match may come a little later than ours.
      if (matched_at && std::chrono::steady_clock::now() - *matched_at >= std::chrono::milliseconds(100)) {
        forger.start_answering();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    forger.report();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forger: %s\n", e.what());
    return 2;
  }
  return 0;
}
