// gait-replay: publishes a recording on the gaitdds input topics with its
// original timing (docs/recorder.md#gait-replay), e.g. to drive the services
// in integration tests.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>
#include <type_traits>

#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include "gaitdds/service/bundle_writer.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/host_clock.hpp"
#include "gaitdds/service/shutdown_signal.hpp"
#include "gaitdds/service/topic_names.hpp"
#include "gaitdds/service/typed_writer.hpp"
#include "gaitdds/tools/command_line.hpp"
#include "replay_source.hpp"

namespace {

using namespace gaitdds;
using Clock = std::chrono::steady_clock;

// The three input topics, written as the sensor bridge writes them (gait/imu
// and gait/contact in bundles too, for the recorder).
struct InputWriters {
  explicit InputWriters(service::DdsSession& session)
      : imu(session, service::topics::kImu, service::profiles::kReplayWriter),
        imu_bundle(session, service::topics::kImuBundle),
        contact(session, service::topics::kContact, service::profiles::kReplayWriter),
        contact_bundle(session, service::topics::kContactBundle),
        mode_label(session, service::topics::kModeLabel, service::profiles::kReplayWriter) {}

  // Stamps the host time now, as the bridge does when a frame arrives.
  bool publish(tools::ReplayEvent& event) {
    return std::visit(
        [&](auto& sample) {
          sample.host_time_ns(service::realtime_ns());
          using T = std::decay_t<decltype(sample)>;
          if constexpr (std::is_same_v<T, msg::ImuSample>) {
            return write_and_bundle(imu, imu_bundle, sample);
          } else if constexpr (std::is_same_v<T, msg::ContactSample>) {
            return write_and_bundle(contact, contact_bundle, sample);
          } else {
            return mode_label.write(sample);
          }
        },
        event.sample);
  }
  template <typename Writer, typename Bundle, typename Sample>
  static bool write_and_bundle(Writer& writer, Bundle& bundle, const Sample& sample) {
    if (!writer.write(sample)) {
      return false;
    }
    bundle.add(sample);
    return true;
  }
  // Readers of gait/imu, one by one or in bundles.
  [[nodiscard]] std::int32_t imu_readers() const {
    return imu.counters().matched_readers + imu_bundle.counters().matched_readers;
  }
  // Blocks until every matched reader has acknowledged what was written:
  // the pace of a replay "as fast as the readers acknowledge". A bundle's
  // reader acknowledges at the writer's next heartbeat (within 100 ms), so
  // the bundles are waited for once every kBundlesPerWait bundles: often
  // enough that none is unacknowledged when the writer's history (64) drops it.
  void wait_for_readers(std::chrono::milliseconds timeout) {
    const eprosima::fastrtps::Duration_t limit = fastdds_duration(timeout);
    imu.writer().wait_for_acknowledgments(limit);
    contact.writer().wait_for_acknowledgments(limit);
    mode_label.writer().wait_for_acknowledgments(limit);
    wait_every_few_bundles(imu_bundle, imu_bundles_waited_for_, limit);
    wait_every_few_bundles(contact_bundle, contact_bundles_waited_for_, limit);
  }
  // At the end: every bundle too.
  void flush_and_wait_for_readers(std::chrono::milliseconds timeout) {
    imu_bundle.flush();
    contact_bundle.flush();
    wait_for_readers(timeout);
    imu_bundle.writer().wait_for_acknowledgments(fastdds_duration(timeout));
    contact_bundle.writer().wait_for_acknowledgments(fastdds_duration(timeout));
  }

  service::TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType> imu;
  service::ImuBundleWriter imu_bundle;
  service::TypedWriter<msg::ContactSample, msg::ContactSamplePubSubType> contact;
  service::ContactBundleWriter contact_bundle;
  service::TypedWriter<msg::ModeLabel, msg::ModeLabelPubSubType> mode_label;

 private:
  static eprosima::fastrtps::Duration_t fastdds_duration(std::chrono::milliseconds timeout) {
    return eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) / 1000.0);
  }
  template <typename Bundle>
  static void wait_every_few_bundles(Bundle& bundle, std::uint64_t& waited_for, eprosima::fastrtps::Duration_t limit) {
    const std::uint64_t written = bundle.counters().written;
    if (written - waited_for >= kBundlesPerWait) {
      bundle.writer().wait_for_acknowledgments(limit);
      waited_for = written;
    }
  }
  static constexpr std::uint64_t kBundlesPerWait = 16;
  std::uint64_t imu_bundles_waited_for_ = 0;
  std::uint64_t contact_bundles_waited_for_ = 0;
};

struct Request {
  std::string recording_path;
  std::string profiles_file;
  int domain_id = 0;
  double speed = 1.0;
  std::string device_id;
  int wait_readers = 0;
  double wait_readers_s = 30.0;
  double linger_s = 0.5;
  std::string security_dir;
};

void add_options(CLI::App& app, Request& r) {
  app.add_option("recording", r.recording_path, "recording.csv (with its .yaml) or recording.mcap")->required();
  app.add_option("--qos-file", r.profiles_file, "Fast DDS profiles (deploy/qos/gaitdds_profiles.xml)")->required();
  app.add_option("--domain", r.domain_id, "DDS domain")->capture_default_str();
  app.add_option("--speed", r.speed, "1 = real time, 4 = four times faster, 0 = as fast as the readers acknowledge")
      ->capture_default_str();
  app.add_option("--device-id", r.device_id, "CSV only: publish as this device (default: the recording's)");
  app.add_option("--wait-readers", r.wait_readers,
                 "wait until this many gait/imu readers (one by one or in bundles) have matched")
      ->capture_default_str();
  app.add_option("--wait-readers-s", r.wait_readers_s, "give up waiting for readers after this long (exit 1)")
      ->capture_default_str();
  app.add_option("--security-dir", r.security_dir,
                 "DDS Security: publish with the sensor_bridge identity of this folder (docs/security.md)");
  app.add_option("--linger-s", r.linger_s, "stay after the last sample so readers receive it")->capture_default_str();
}

// False if fewer gait/imu readers than asked for matched in time (or a stop came first).
bool wait_for_readers(const Request& request, InputWriters& writers, service::ShutdownSignal& shutdown) {
  const auto wait_until = Clock::now() + std::chrono::duration<double>(request.wait_readers_s);
  while (writers.imu_readers() < request.wait_readers) {
    if (Clock::now() > wait_until || shutdown.wait_for(std::chrono::milliseconds(20))) {
      std::fprintf(stderr, "gait-replay: %d of %d gait/imu readers matched after %.0f s\n", writers.imu_readers(),
                   request.wait_readers, request.wait_readers_s);
      return false;
    }
  }
  return true;
}

// Publishes every event on the recording's clock (or paced by acknowledgements); the exit code.
int publish_all(const Request& request, tools::ReplaySource& source, InputWriters& writers,
                service::ShutdownSignal& shutdown) {
  std::printf("gait-replay: publishing %zu samples of %s at %s\n", source.events.size(), source.description.c_str(),
              request.speed == 0.0 ? "full speed" : (std::to_string(request.speed) + "x").c_str());
  std::fflush(stdout);
  const auto start = Clock::now();
  std::size_t published = 0;
  std::size_t failed = 0;
  for (tools::ReplayEvent& event : source.events) {
    if (request.speed > 0.0) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(event.time_s / request.speed)));
    } else if (published % 8 == 0) {
      writers.wait_for_readers(std::chrono::milliseconds(1000));
    }
    if (shutdown.requested()) {
      break;
    }
    (writers.publish(event) ? published : failed) += 1;
  }
  writers.flush_and_wait_for_readers(std::chrono::milliseconds(2000));
  shutdown.wait_for(std::chrono::milliseconds(static_cast<long>(request.linger_s * 1000)));
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("gait-replay: published %zu samples in %.2f s (%zu failed, %zu skipped in the recording)\n", published,
              elapsed_s, failed, source.skipped);
  return failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  service::ShutdownSignal shutdown;
  CLI::App app{
      "gait-replay: publishes a recording (labelled CSV or the recorder's MCAP) on gait/imu, gait/contact and\n"
      "gait/mode_label with its original inter-sample timing, in real time, N times faster, or as fast as the\n"
      "readers acknowledge."};
  Request request;
  add_options(app, request);
  if (const std::optional<int> exit_code = gaitdds::tools::parse_command_line(app, argc, argv)) {
    return *exit_code;
  }
  if (!(request.speed >= 0.0)) {
    std::fprintf(stderr, "gait-replay: --speed must be >= 0\n");
    return 2;
  }

  tools::ReplaySource source;
  try {
    const bool mcap = std::filesystem::path(request.recording_path).extension() == ".mcap";
    source = mcap ? tools::read_mcap_source(request.recording_path)
                  : tools::read_csv_source(request.recording_path, request.device_id);
    service::load_qos_profiles(request.profiles_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-replay: %s\n", e.what());
    return 2;
  }
  if (source.events.empty()) {
    std::fprintf(stderr, "gait-replay: %s: nothing to publish\n", request.recording_path.c_str());
    return 2;
  }
  try {
    // The replay publishes what the bridge publishes, so with security it is the bridge.
    service::DdsSession session(
        {.profiles_file = request.profiles_file,
         .domain_id = request.domain_id,
         .participant_profile = request.security_dir.empty() ? "gaitdds_participant" : "gaitdds_participant_secure",
         .participant_name = "gaitdds gait-replay",
         .security_dir = request.security_dir,
         .security_role = "sensor_bridge"});
    InputWriters writers(session);
    if (!wait_for_readers(request, writers, shutdown)) {
      return 1;
    }
    return publish_all(request, source, writers, shutdown);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait-replay: %s\n", e.what());
    return 2;
  }
}
