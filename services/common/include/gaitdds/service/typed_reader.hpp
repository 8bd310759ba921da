#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::service {

struct ReaderCounters {
  std::atomic<std::int32_t> matched_writers{0};
  std::atomic<std::int32_t> alive_writers{0};
  std::atomic<std::uint64_t> received{0};
  std::atomic<std::uint64_t> deadline_misses{0};  // an instance got no sample within the deadline
  std::atomic<std::uint64_t> samples_lost{0};
  std::atomic<std::uint64_t> samples_rejected{0};
  std::atomic<std::uint64_t> incompatible_qos{0};
};

// A writer of the reader's topic appeared, went, or lost or regained its
// liveliness.
struct WriterChange {
  enum class Kind { kMatched, kUnmatched, kAlive, kNotAlive };
  Kind kind;
  fdds::InstanceHandle_t writer;
};

// What the owner of a reader wants to hear. All callbacks run on the
// reader's Fast DDS listener thread; unset ones are skipped.
template <typename T>
struct ReaderCallbacks {
  std::function<void(const T&, const fdds::SampleInfo&)> on_sample;
  std::function<void(const fdds::InstanceHandle_t&)> on_deadline_missed;
  std::function<void(const WriterChange&)> on_writer_change;
};

// A DataReader for one topic type, created from an XML profile, that hands
// each valid sample to a callback as soon as it arrives.
template <typename T, typename PubSubType>
class TypedReader {
 public:
  TypedReader(DdsSession& session, const std::string& topic_name, const std::string& profile,
              ReaderCallbacks<T> callbacks)
      : session_(session), listener_(*this), callbacks_(std::move(callbacks)) {
    reader_ = session.subscriber().create_datareader_with_profile(session.topic<PubSubType>(topic_name), profile,
                                                                  &listener_, fdds::StatusMask::all());
    if (reader_ == nullptr) {
      throw StartupError(
          "cannot create the " + topic_name + " reader from QoS profile '" + profile +
          "' (is deploy/qos/gaitdds_profiles.xml loaded? with DDS Security: do the permissions allow it?)");
    }
  }
  ~TypedReader() {
    reader_->set_listener(nullptr);
    session_.subscriber().delete_datareader(reader_);
  }
  TypedReader(const TypedReader&) = delete;
  TypedReader& operator=(const TypedReader&) = delete;

  [[nodiscard]] const ReaderCounters& counters() const { return counters_; }

 private:
  class Listener final : public fdds::DataReaderListener {
   public:
    explicit Listener(TypedReader& owner) : owner_(owner) {}
    void on_data_available(fdds::DataReader* reader) override {
      fdds::SampleInfo info;
      while (reader->take_next_sample(&owner_.sample_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) {
          continue;  // a dispose or unregister, not data
        }
        ++owner_.counters_.received;
        if (owner_.callbacks_.on_sample) {
          owner_.callbacks_.on_sample(owner_.sample_, info);
        }
      }
    }
    void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
      owner_.counters_.matched_writers = status.current_count;
      if (status.current_count_change != 0) {
        owner_.tell(status.current_count_change > 0 ? WriterChange::Kind::kMatched : WriterChange::Kind::kUnmatched,
                    status.last_publication_handle);
      }
    }
    void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& status) override {
      ++owner_.counters_.deadline_misses;
      if (owner_.callbacks_.on_deadline_missed) {
        owner_.callbacks_.on_deadline_missed(status.last_instance_handle);
      }
    }
    void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
      owner_.counters_.alive_writers = status.alive_count;
      if (status.alive_count_change > 0) {
        owner_.tell(WriterChange::Kind::kAlive, status.last_publication_handle);
      } else if (status.not_alive_count_change > 0) {
        owner_.tell(WriterChange::Kind::kNotAlive, status.last_publication_handle);
      }
    }
    void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) override {
      owner_.counters_.samples_lost = static_cast<std::uint64_t>(status.total_count);
    }
    void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& status) override {
      owner_.counters_.samples_rejected = status.total_count;
    }
    void on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus&) override {
      ++owner_.counters_.incompatible_qos;
    }

   private:
    TypedReader& owner_;
  };

  void tell(WriterChange::Kind kind, const fdds::InstanceHandle_t& writer) {
    if (callbacks_.on_writer_change) {
      callbacks_.on_writer_change(WriterChange{kind, writer});
    }
  }

  DdsSession& session_;
  Listener listener_;
  ReaderCallbacks<T> callbacks_;
  ReaderCounters counters_;
  T sample_;
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace gaitdds::service
