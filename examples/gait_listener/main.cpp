// gait_listener: a minimal application of your own that reads gaitdds'
// estimates with plain Fast DDS and the installed gaitdds topic types.
//
//   gait_listener [--domain N] [--seconds S] [--print-every N]
//
// It prints every Nth gait/phase and gait/mode sample and, at the end, how
// many arrived, how many were ESTIMATE_VALID, how many were missing between
// them (source_seq gaps) and how many 10 ms deadlines passed without a
// sample. What a controller must take from it:
//   * act only on status == ESTIMATE_VALID;
//   * put a deadline on the reader, so that a late or missing estimate is an
//     event (on_requested_deadline_missed), not silence;
//   * read RELIABLE, as gaitdds' writers write: a best-effort reader drops
//     what arrives before both sides have matched, and any sample lost later;
//   * a writer keeps no history for late joiners (VOLATILE): the first sample
//     is the first one published after the match, which the listener reports.
#include <gaitdds/msg/gaitddsPubSubTypes.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace fdds = eprosima::fastdds::dds;
using gaitdds::msg::EstimateStatus;
using gaitdds::msg::GaitPhaseEstimate;
using gaitdds::msg::ModeEstimate;

namespace {

std::atomic<bool> stop_requested{false};

struct Options {
  int domain_id = 0;
  int seconds = 0;  // 0: until Ctrl-C
  long print_every = 200;
};

bool parse_options(int argc, char** argv, Options& options) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view flag = argv[i];
    char* end = nullptr;
    const long value = std::strtol(argv[i + 1], &end, 10);
    if (*end != '\0' || value < 0) return false;
    if (flag == "--domain" && value <= 232) {
      options.domain_id = static_cast<int>(value);
    } else if (flag == "--seconds" && value <= 86400) {
      options.seconds = static_cast<int>(value);
    } else if (flag == "--print-every" && value > 0) {
      options.print_every = value;
    } else {
      return false;
    }
  }
  return argc % 2 == 1;
}

const char* mode_name(gaitdds::msg::LocomotionMode mode) {
  switch (mode) {
    case gaitdds::msg::LEVEL_WALKING:
      return "level walking";
    case gaitdds::msg::STAIR_ASCENT:
      return "stair ascent";
    case gaitdds::msg::STAIR_DESCENT:
      return "stair descent";
  }
  return "?";
}

// Counts what one reader delivers; prints every Nth sample with print().
template <typename Sample>
class CountingListener : public fdds::DataReaderListener {
 public:
  CountingListener(const char* topic, long print_every) : topic_(topic), print_every_(print_every) {}

  void on_data_available(fdds::DataReader* reader) override {
    Sample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const long n = ++samples_;
      if (sample.status() == gaitdds::msg::ESTIMATE_VALID) ++valid_;
      count_gap(sample);
      if (n % print_every_ == 0) print(sample);
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change > 0) {
      std::printf("gait_listener: %s: matched a writer (%d now)\n", topic_, status.current_count);
    } else if (status.current_count_change < 0) {
      std::printf("gait_listener: %s: a writer left (%d now)\n", topic_, status.current_count);
    }
    std::fflush(stdout);
  }

  void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus&) override {
    ++deadline_misses_;
  }

  void summary() const {
    std::lock_guard lock(mutex_);
    std::printf("gait_listener: %s %ld samples (%ld valid), %ld missing between them, %ld deadline misses\n", topic_,
                samples_.load(), valid_.load(), missing_, deadline_misses_.load());
  }

 private:
  static const char* status_text(EstimateStatus status) {
    return status == gaitdds::msg::ESTIMATE_VALID ? "valid" : "NOT VALID";
  }
  static void print(const GaitPhaseEstimate& e) {
    std::printf("%s seq %u: phase %5.1f %%, slope %+5.1f deg (%s)\n", e.device_id().c_str(), e.source_seq(),
                e.phase_percent(), e.slope_deg(), status_text(e.status()));
  }
  static void print(const ModeEstimate& e) {
    std::printf("%s seq %u: %s (%s)\n", e.device_id().c_str(), e.source_seq(), mode_name(e.mode()),
                status_text(e.status()));
  }

  // Samples skipped in a device's source_seq since its first sample here (a
  // restarted MCU starts again at a lower number: not a gap).
  void count_gap(const Sample& sample) {
    std::lock_guard lock(mutex_);
    const auto [last, first] = last_seq_.try_emplace(sample.device_id().to_string(), sample.source_seq());
    if (!first && sample.source_seq() > last->second) {
      missing_ += static_cast<long>(sample.source_seq() - last->second - 1);
    }
    last->second = sample.source_seq();
  }

  const char* topic_;
  long print_every_;
  mutable std::mutex mutex_;
  std::map<std::string, std::uint32_t> last_seq_;
  long missing_ = 0;
  std::atomic<long> samples_{0};
  std::atomic<long> valid_{0};
  std::atomic<long> deadline_misses_{0};
};

// One topic and a reliable reader with a 10 ms deadline (two 5 ms sample
// periods, as gaitdds' own readers use) on it.
fdds::DataReader* subscribe(fdds::DomainParticipant& participant, fdds::Subscriber& subscriber, fdds::TypeSupport type,
                            const char* topic_name, fdds::DataReaderListener& listener) {
  type.register_type(&participant);
  fdds::Topic* topic = participant.create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return nullptr;
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 16;  // 80 ms of answers while the listener thread is busy
  qos.deadline().period = eprosima::fastrtps::Duration_t(0, 10'000'000);
  return subscriber.create_datareader(topic, qos, &listener, fdds::StatusMask::all());
}

}  // namespace

constexpr const char* kUsage =
    "usage: gait_listener [--domain 0-232] [--seconds S] [--print-every N]\n"
    "  reads gait/phase and gait/mode of a gaitdds deployment on DOMAIN (default 0; the demo runs on 17),\n"
    "  prints every Nth sample (default 200) and, after S seconds (default: until Ctrl-C), what arrived\n";

int main(int argc, char** argv) {
  Options options;
  if (argc == 2 && (std::string_view(argv[1]) == "--help" || std::string_view(argv[1]) == "-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!parse_options(argc, argv, options)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  std::signal(SIGINT, [](int) { stop_requested = true; });
  std::signal(SIGTERM, [](int) { stop_requested = true; });

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(options.domain_id, fdds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) {
    std::fprintf(stderr, "gait_listener: cannot create a participant on domain %d\n", options.domain_id);
    return 2;
  }
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  CountingListener<GaitPhaseEstimate> phase_listener("gait/phase", options.print_every);
  CountingListener<ModeEstimate> mode_listener("gait/mode", options.print_every);
  const bool subscribed =
      subscriber != nullptr &&
      subscribe(*participant, *subscriber, fdds::TypeSupport(new gaitdds::msg::GaitPhaseEstimatePubSubType()),
                "gait/phase", phase_listener) != nullptr &&
      subscribe(*participant, *subscriber, fdds::TypeSupport(new gaitdds::msg::ModeEstimatePubSubType()), "gait/mode",
                mode_listener) != nullptr;
  if (!subscribed) {
    std::fprintf(stderr, "gait_listener: cannot subscribe to gait/phase and gait/mode\n");
    return 2;
  }
  std::printf("gait_listener: reading gait/phase and gait/mode on domain %d\n", options.domain_id);
  std::fflush(stdout);

  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(options.seconds);
  while (!stop_requested && (options.seconds == 0 || std::chrono::steady_clock::now() < end)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  phase_listener.summary();
  mode_listener.summary();
  return 0;
}
