// gait-latency: the bare Fast DDS reference for the end-to-end latency
// benchmark (bench/latency/run.sh), and the status watcher that counts the
// services' deadline misses and sequence gaps during it.
//
//   gait-latency echo --reply phase|mode   stands in for the estimator or the
//       classifier: answers every gait/imu sample at once with an empty
//       gait/phase or gait/mode message — same types, sizes, topics and QoS
//       profiles as the services, no computation.
//   gait-latency ping --seconds S          stands in for the bridge: publishes
//       gait/imu at 200 Hz and times each sample until both answers are back.
//   gait-latency status --seconds S        reads gait/status and prints how
//       many deadline misses and sequence gaps each service counted in those
//       S seconds.
//
// Times are CLOCK_MONOTONIC of the pinging host; ping prints one line
//   reference: N samples, median X us, p99 X us, p99.9 X us, max X us, lost N
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "latency_summary.hpp"

namespace {

using namespace gaitdds;
using service::monotonic_ns;
namespace topics = service::topics;
namespace profiles = service::profiles;
namespace fdds = eprosima::fastdds::dds;

constexpr std::int64_t kSamplePeriodNs = 5'000'000;  // 200 Hz
constexpr const char* kDeviceId = "right_shank";     // the services' default device: same message sizes

struct DdsArgs {
  std::string profiles_file;
  int domain_id = 0;
  std::string security_dir;  // DDS Security: each part uses the identity of the service it stands for
};

service::DdsSession make_session(const DdsArgs& args, const std::string& part, const std::string& security_role) {
  service::load_qos_profiles(args.profiles_file);
  const bool secure = !args.security_dir.empty();
  return service::DdsSession({.profiles_file = args.profiles_file,
                              .domain_id = args.domain_id,
                              .participant_profile = secure ? "gaitdds_participant_secure" : "gaitdds_participant",
                              .participant_name = "gait-latency " + part,
                              .security_dir = args.security_dir,
                              .security_role = security_role});
}

void wait_for_match(const service::WriterCounters& counters, service::ShutdownSignal& shutdown) {
  while (counters.matched_readers.load() == 0 && !shutdown.wait_for(std::chrono::milliseconds(50))) {
  }
}

// Answers every gait/imu sample at once with an Estimate on `topic`.
template <typename Estimate, typename PubSubType>
int run_echo(const DdsArgs& args, const char* topic, service::ShutdownSignal& shutdown) {
  service::DdsSession session = make_session(args, std::string("echo ") + topic,
                                             std::string(topic) == topics::kPhase ? "estimator" : "classifier");
  service::TypedWriter<Estimate, PubSubType> writer(session, topic, profiles::kEstimateWriter);
  Estimate answer;
  service::TypedReader<msg::ImuSample, msg::ImuSamplePubSubType> imu_reader(
      session, topics::kImu, profiles::kImuReader,
      {.on_sample =
           [&](const msg::ImuSample& sample, const fdds::SampleInfo&) {
             answer.device_id(sample.device_id());
             answer.source_seq(sample.seq());
             writer.write(answer);
           },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  std::printf("gait-latency echo: answering gait/imu on %s\n", topic);
  std::fflush(stdout);
  while (!shutdown.wait_for(std::chrono::milliseconds(200))) {
  }
  return 0;
}

// Send times by sequence number and which answers came back.
class RoundTrips {
 public:
  explicit RoundTrips(std::size_t samples) : sent_ns_(samples, -1), answers_(samples, 0) {
    latencies_us_.reserve(samples);
  }
  void sent(std::uint32_t seq, std::int64_t now_ns) {
    std::lock_guard lock(mutex_);
    sent_ns_[seq] = now_ns;
  }
  void answered(std::uint32_t seq, unsigned char answer_bit, std::int64_t now_ns) {
    std::lock_guard lock(mutex_);
    if (seq >= sent_ns_.size() || sent_ns_[seq] < 0 || (answers_[seq] & answer_bit) != 0) return;
    answers_[seq] = static_cast<unsigned char>(answers_[seq] | answer_bit);
    if (answers_[seq] == 3) latencies_us_.push_back(static_cast<double>(now_ns - sent_ns_[seq]) / 1000.0);
  }
  void print(std::size_t sent_count) {
    std::lock_guard lock(mutex_);
    bench::print_round_trips("reference", latencies_us_, sent_count);
  }

 private:
  std::mutex mutex_;
  std::vector<std::int64_t> sent_ns_;
  std::vector<unsigned char> answers_;
  std::vector<double> latencies_us_;
};

int run_ping(const DdsArgs& args, double seconds, service::ShutdownSignal& shutdown) {
  service::DdsSession session = make_session(args, "ping", "sensor_bridge");
  const auto samples = static_cast<std::size_t>(seconds * 200.0);
  RoundTrips trips(samples);
  service::TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType> imu_writer(session, topics::kImu,
                                                                            profiles::kImuWriter);
  service::TypedReader<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType> phase_reader(
      session, topics::kPhase, profiles::kEstimateReader,
      {.on_sample = [&](const msg::GaitPhaseEstimate& e,
                        const fdds::SampleInfo&) { trips.answered(e.source_seq(), 1, monotonic_ns()); },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  service::TypedReader<msg::ModeEstimate, msg::ModeEstimatePubSubType> mode_reader(
      session, topics::kMode, profiles::kEstimateReader,
      {.on_sample = [&](const msg::ModeEstimate& e,
                        const fdds::SampleInfo&) { trips.answered(e.source_seq(), 2, monotonic_ns()); },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  wait_for_match(imu_writer.counters(), shutdown);
  while (phase_reader.counters().matched_writers.load() == 0 || mode_reader.counters().matched_writers.load() == 0) {
    if (shutdown.wait_for(std::chrono::milliseconds(50))) return 1;
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));  // both echoes match our writer too

  msg::ImuSample sample;
  sample.device_id(kDeviceId);
  std::int64_t next_ns = monotonic_ns();
  std::size_t sent = 0;
  for (; sent < samples && !shutdown.requested(); ++sent) {
    next_ns += kSamplePeriodNs;
    std::this_thread::sleep_for(std::chrono::nanoseconds(next_ns - monotonic_ns()));
    sample.seq(static_cast<std::uint32_t>(sent));
    trips.sent(static_cast<std::uint32_t>(sent), monotonic_ns());
    imu_writer.write(sample);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last answers
  trips.print(sent);
  return 0;
}

int run_status(const DdsArgs& args, double seconds, service::ShutdownSignal& shutdown) {
  service::DdsSession session = make_session(args, "status", "listener");
  // Per service, the first and the last status of the window.
  struct Counts {
    std::uint64_t deadline_misses = 0;
    std::uint64_t sequence_gaps = 0;
  };
  std::mutex mutex;
  std::map<std::string, std::pair<Counts, Counts>> counts;
  service::TypedReader<msg::ServiceStatus, msg::ServiceStatusPubSubType> status_reader(
      session, topics::kStatus, profiles::kLatchedReader,
      {.on_sample =
           [&](const msg::ServiceStatus& s, const fdds::SampleInfo&) {
             std::lock_guard lock(mutex);
             const std::string name = s.service_name().to_string() + "@" + s.host_name().to_string();
             const Counts now{s.deadline_misses(), s.sequence_gaps()};
             counts.try_emplace(name, now, now).first->second.second = now;
           },
       .on_deadline_missed = {},
       .on_writer_change = {}});
  shutdown.wait_for(std::chrono::milliseconds(static_cast<long>(seconds * 1000.0)));
  std::lock_guard lock(mutex);
  for (const auto& [name, window] : counts) {
    std::printf("deadline misses: %s %llu\n", name.c_str(),
                static_cast<unsigned long long>(window.second.deadline_misses - window.first.deadline_misses));
    std::printf("sequence gaps: %s %llu\n", name.c_str(),
                static_cast<unsigned long long>(window.second.sequence_gaps - window.first.sequence_gaps));
  }
  return counts.empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  service::ShutdownSignal shutdown;
  CLI::App app{"gait-latency: bare Fast DDS round trip and deadline-miss watcher for bench/latency/run.sh"};
  DdsArgs args;
  app.add_option("--profiles-file", args.profiles_file, "Fast DDS XML profiles (deploy/qos/gaitdds_profiles.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--domain", args.domain_id, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--security-dir", args.security_dir, "DDS Security identities (deploy/security/make-identities.sh)");
  std::string reply;
  double seconds = 60.0;
  auto* echo = app.add_subcommand("echo", "answer gait/imu at once, like the estimator or the classifier");
  echo->add_option("--reply", reply, "which answer")->required()->check(CLI::IsMember({"phase", "mode"}));
  auto* ping = app.add_subcommand("ping", "publish gait/imu at 200 Hz and time both answers");
  ping->add_option("--seconds", seconds, "how long")->check(CLI::Range(1.0, 3600.0));
  auto* status = app.add_subcommand("status", "count the services' deadline misses and sequence gaps on gait/status");
  status->add_option("--seconds", seconds, "how long")->check(CLI::Range(1.0, 3600.0));
  app.require_subcommand(1);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  try {
    if (echo->parsed() && reply == "phase") {
      return run_echo<msg::GaitPhaseEstimate, msg::GaitPhaseEstimatePubSubType>(args, topics::kPhase, shutdown);
    }
    if (echo->parsed()) return run_echo<msg::ModeEstimate, msg::ModeEstimatePubSubType>(args, topics::kMode, shutdown);
    if (ping->parsed()) return run_ping(args, seconds, shutdown);
    return run_status(args, seconds, shutdown);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-latency: %s\n", e.what());
    return 2;
  }
}
