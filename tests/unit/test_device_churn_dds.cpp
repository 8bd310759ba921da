// What Fast DDS 2.9 does with devices that come and go on a keyed topic: a
// writer and a reader hold at most max_instances devices, and only an
// unregistered instance frees its slot. The estimator and the classifier
// rely on this when they release an idle device (docs/reliability.md).
#include <gaitdds/msg/gaitddsPubSubTypes.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "dds_suite.hpp"
#include "gaitdds/service/dds_session.hpp"
#include "gaitdds/service/typed_reader.hpp"
#include "gaitdds/service/typed_writer.hpp"

using namespace gaitdds;
using namespace gaitdds::service;

namespace {

constexpr int kMaxInstances = 4;
constexpr int kSamplesPerDevice = 20;

// gait/imu's writer and reader profiles, with room for four devices only.
std::string write_small_profiles() {
  const auto path = std::filesystem::temp_directory_path() / "gaitdds_churn_profiles.xml";
  const std::string limits =
      "<topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos><resourceLimitsQos>"
      "<max_samples>64</max_samples><max_instances>" +
      std::to_string(kMaxInstances) +
      "</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>";
  const std::string qos =
      "<qos><reliability><kind>RELIABLE</kind></reliability><deadline><period><sec>0</sec>"
      "<nanosec>10000000</nanosec></period></deadline></qos>";
  std::ofstream(path) << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
                         "<profiles xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
                         "<data_writer profile_name=\"four_devices_writer\">"
                      << limits << qos << "</data_writer>\n<data_reader profile_name=\"four_devices_reader\">" << limits
                      << qos << "</data_reader>\n</profiles>\n";
  return path.string();
}

class FourDeviceTopic {
 public:
  FourDeviceTopic(DdsSession& session, const std::string& topic)
      : reader_(session, topic, "four_devices_reader",
                {.on_sample = [this](const msg::ImuSample& s, const fdds::SampleInfo&) { on_sample(s); },
                 .on_deadline_missed = {},
                 .on_writer_change = {}}),
        writer_(session, topic, "four_devices_writer") {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (writer_.counters().matched_readers < 1 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  // Writes the device's samples, waits until the reader has them all (≤ 2 s),
  // and returns how many it got; unregisters the device afterwards if asked.
  int stream(const std::string& device_id, bool unregister_after) {
    msg::ImuSample sample;
    sample.device_id(device_id);
    for (std::uint32_t seq = 0; seq < kSamplesPerDevice; ++seq) {
      sample.seq(seq);
      (void)writer_.write(sample);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::unique_lock lock(mutex_);
    arrived_.wait_for(lock, std::chrono::seconds(2), [&] { return received_[device_id] == kSamplesPerDevice; });
    const int received = received_[device_id];
    lock.unlock();
    if (unregister_after) {
      EXPECT_TRUE(writer_.unregister(sample)) << device_id;
    }
    return received;
  }

  [[nodiscard]] std::uint64_t write_failures() const { return writer_.counters().write_failures; }

 private:
  void on_sample(const msg::ImuSample& sample) {
    {
      std::lock_guard lock(mutex_);
      ++received_[sample.device_id().to_string()];
    }
    arrived_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable arrived_;
  std::map<std::string, int> received_;
  TypedReader<msg::ImuSample, msg::ImuSamplePubSubType> reader_;
  TypedWriter<msg::ImuSample, msg::ImuSamplePubSubType> writer_;
};

class DeviceChurn : public gaitdds::test::DdsSuite<86> {
 protected:
  static void SetUpTestSuite() {
    load_qos_profiles(write_small_profiles());
    DdsSuite::SetUpTestSuite();
  }
};

}  // namespace

TEST_F(DeviceChurn, ThreeTimesMaxInstancesDevicesComeAndGoWhenEachIsUnregistered) {
  FourDeviceTopic topic(*session_, "test/churn_unregistered");
  for (int k = 0; k < 3 * kMaxInstances; ++k) {
    const std::string id = "churn" + std::to_string(k);
    EXPECT_EQ(topic.stream(id, true), kSamplesPerDevice) << id;
  }
  EXPECT_EQ(topic.write_failures(), 0U);
}

// Why the services unregister: without it the fifth device is refused.
TEST_F(DeviceChurn, WithoutUnregisteringTheDeviceAfterMaxInstancesIsRefused) {
  FourDeviceTopic topic(*session_, "test/churn_kept");
  for (int k = 0; k < kMaxInstances; ++k) {
    EXPECT_EQ(topic.stream("kept" + std::to_string(k), false), kSamplesPerDevice);
  }
  EXPECT_EQ(topic.stream("one_too_many", false), 0);
  EXPECT_EQ(topic.write_failures(), static_cast<std::uint64_t>(kSamplesPerDevice));
}
