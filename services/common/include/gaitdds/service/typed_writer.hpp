#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>

#include <atomic>
#include <cstdint>
#include <string>

#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::service {

// What a writer's listener saw; read by the status reporter.
struct WriterCounters {
  std::atomic<std::int32_t> matched_readers{0};
  std::atomic<std::uint64_t> written{0};
  std::atomic<std::uint64_t> write_failures{0};
  std::atomic<std::uint64_t> unregistered{0};     // instances (devices) given up
  std::atomic<std::uint64_t> deadline_misses{0};  // we did not write within our offered deadline
  std::atomic<std::uint64_t> liveliness_lost{0};
  std::atomic<std::uint64_t> incompatible_qos{0};
};

// Every writer has a listener: counters for the status topic, and Fast DDS
// 2.9 must never be left to deliver a deadline event to a writer without one.
class CountingWriterListener final : public fdds::DataWriterListener {
 public:
  explicit CountingWriterListener(WriterCounters& counters) : counters_(counters) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    counters_.matched_readers = status.current_count;
  }
  void on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus&) override {
    ++counters_.deadline_misses;
  }
  void on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus&) override {
    ++counters_.incompatible_qos;
  }
  void on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus&) override {
    ++counters_.liveliness_lost;
  }

 private:
  WriterCounters& counters_;
};

// A DataWriter for one topic type, created from an XML profile.
template <typename T, typename PubSubType>
class TypedWriter {
 public:
  TypedWriter(DdsSession& session, const std::string& topic_name, const std::string& profile)
      : session_(session), listener_(counters_) {
    writer_ = session.publisher().create_datawriter_with_profile(session.topic<PubSubType>(topic_name), profile,
                                                                 &listener_, fdds::StatusMask::all());
    if (writer_ == nullptr) {
      throw StartupError(
          "cannot create the " + topic_name + " writer from QoS profile '" + profile +
          "' (is deploy/qos/gaitdds_profiles.xml loaded? with DDS Security: do the permissions allow it?)");
    }
  }
  ~TypedWriter() { session_.publisher().delete_datawriter(writer_); }
  TypedWriter(const TypedWriter&) = delete;
  TypedWriter& operator=(const TypedWriter&) = delete;

  bool write(const T& sample) {
    // Fast DDS takes a non-const pointer but does not modify the sample.
    if (writer_->write(const_cast<T*>(&sample))) {
      ++counters_.written;
      return true;
    }
    ++counters_.write_failures;
    return false;
  }

  // Tells the readers that this writer has nothing more for the instance
  // whose key `key_holder` carries, and frees the instance in this writer
  // (its history slots and deadline); false if it was not registered.
  bool unregister(const T& key_holder) {
    if (writer_->unregister_instance(const_cast<T*>(&key_holder), fdds::HANDLE_NIL) ==
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      ++counters_.unregistered;
      return true;
    }
    return false;
  }

  [[nodiscard]] const WriterCounters& counters() const { return counters_; }
  [[nodiscard]] fdds::DataWriter& writer() { return *writer_; }

 private:
  DdsSession& session_;
  WriterCounters counters_;
  CountingWriterListener listener_;
  fdds::DataWriter* writer_ = nullptr;
};

}  // namespace gaitdds::service
