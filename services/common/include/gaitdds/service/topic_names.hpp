#pragma once

// The topic names of docs/topics.md and the XML profile names of
// deploy/qos/gaitdds_profiles.xml, in one place.
namespace gaitdds::service {

namespace topics {
inline constexpr const char* kImu = "gait/imu";
inline constexpr const char* kContact = "gait/contact";
inline constexpr const char* kModeLabel = "gait/mode_label";
inline constexpr const char* kPhase = "gait/phase";
inline constexpr const char* kMode = "gait/mode";
inline constexpr const char* kCalibration = "gait/calibration";
inline constexpr const char* kStatus = "gait/status";
inline constexpr const char* kImuHistoryRequest = "gait/imu_history_request";
inline constexpr const char* kImuHistory = "gait/imu_history";
// The batched forms, for a bridge that serves many devices (docs/topics.md#batches).
inline constexpr const char* kImuBatch = "gait/imu_batch";
inline constexpr const char* kPhaseBatch = "gait/phase_batch";
inline constexpr const char* kModeBatch = "gait/mode_batch";
// Every sample of the per-sample streams again, in bundles, for the recorder (docs/topics.md#bundles).
inline constexpr const char* kImuBundle = "gait/imu_bundle";
inline constexpr const char* kContactBundle = "gait/contact_bundle";
inline constexpr const char* kPhaseBundle = "gait/phase_bundle";
inline constexpr const char* kModeBundle = "gait/mode_bundle";
}  // namespace topics

namespace profiles {
inline constexpr const char* kImuWriter = "imu_writer";
inline constexpr const char* kImuReader = "imu_reader";
inline constexpr const char* kEstimateWriter = "estimate_writer";
inline constexpr const char* kEstimateReader = "estimate_reader";
inline constexpr const char* kDownlinkReader = "downlink_reader";
inline constexpr const char* kLabelWriter = "label_writer";
inline constexpr const char* kLabelReader = "label_reader";
inline constexpr const char* kLatchedWriter = "latched_writer";
inline constexpr const char* kLatchedReader = "latched_reader";
inline constexpr const char* kRecorderReader = "recorder_reader";
inline constexpr const char* kRecorderLatchedReader = "recorder_latched_reader";
inline constexpr const char* kReplayWriter = "replay_writer";
inline constexpr const char* kLiveViewReader = "live_view_reader";
inline constexpr const char* kHistoryRequestWriter = "history_request_writer";
inline constexpr const char* kHistoryRequestReader = "history_request_reader";
inline constexpr const char* kHistoryWriter = "history_writer";
inline constexpr const char* kHistoryReader = "history_reader";
inline constexpr const char* kImuBatchWriter = "imu_batch_writer";
inline constexpr const char* kImuBatchReader = "imu_batch_reader";
inline constexpr const char* kEstimateBatchWriter = "estimate_batch_writer";
inline constexpr const char* kDownlinkBatchReader = "downlink_batch_reader";
inline constexpr const char* kRecorderBatchReader = "recorder_batch_reader";
inline constexpr const char* kLiveViewBatchReader = "live_view_batch_reader";
inline constexpr const char* kBundleWriter = "bundle_writer";
}  // namespace profiles

}  // namespace gaitdds::service
