#pragma once

// Training on recordings as other sensors and other donnings would have made
// them: each device's walks again, the sensor turned on the shank and
// sampling slower, the person walking at another cadence. The per-donning
// normalisation already takes out any gain and offset of a channel (it is
// linear per channel), so those are not drawn.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::training {

struct AugmentationOptions {
  std::size_t copies = 0;  // altered copies of every training device's recordings (0: none)
  // Each copy turned about each shank axis by an angle drawn uniformly in
  // ±rotation_deg (anterior, then proximal, then right).
  double rotation_deg = 0.0;
  // Each copy sampled at one of these rates, drawn uniformly (empty: at its own rate).
  std::vector<double> source_rates_hz;
  // Each copy's walks stretched in time by a factor drawn uniformly in
  // 1 ± time_stretch_percent / 100 (import::stretch_time): another cadence.
  double time_stretch_percent = 0.0;
  std::uint64_t seed = 1;

  [[nodiscard]] bool any() const { return copies > 0; }
};

// What one copy of one device was given.
struct DeviceAlteration {
  std::string subject;
  std::string device_id;  // the original device
  std::size_t copy = 0;   // 1-based
  double turn_deg[3] = {0.0, 0.0, 0.0};
  double source_rate_hz = 0.0;   // 0: its own rate
  double duration_factor = 1.0;  // above 1: walked slower

  [[nodiscard]] std::string describe() const;  // "hugadb-01 hugadb-right-shank copy 1: turned ..."
};

struct AugmentedRecordings {
  std::vector<formats::Recording> recordings;  // the copies only, in order: copy, then input order
  std::vector<std::size_t> source_index;       // which input recording each one alters
  std::vector<DeviceAlteration> alterations;   // one per device and copy
};

// Every recording of one device (subject and device id) in one copy is
// altered the same way, as one donning of one sensor would be, and is a
// device of its own for the normalisation (device id "<id>+copy<k>"). The
// draws depend on the seed and on the devices in sorted order only, not on
// the order of the files.
[[nodiscard]] AugmentedRecordings augment_recordings(const AugmentationOptions& options,
                                                     const std::vector<formats::Recording>& recordings);

}  // namespace gaitdds::offline::training
