#include "gaitdds/offline/training/augmentation.hpp"

#include <cstdio>
#include <map>
#include <utility>

#include "gaitdds/core/nn/random.hpp"
#include "gaitdds/offline/import/sensor_changes.hpp"

namespace gaitdds::offline::training {

std::string DeviceAlteration::describe() const {
  char text[256];
  std::snprintf(text, sizeof text, "%s %s copy %zu: turned %+.1f° / %+.1f° / %+.1f° about anterior / proximal / right",
                subject.c_str(), device_id.c_str(), copy, turn_deg[0], turn_deg[1], turn_deg[2]);
  std::string out = text;
  if (duration_factor != 1.0) {
    std::snprintf(text, sizeof text, ", stretched in time x%.3f", duration_factor);
    out += text;
  }
  if (source_rate_hz > 0.0) {
    std::snprintf(text, sizeof text, ", sampled at %g Hz", source_rate_hz);
    out += text;
  }
  return out;
}

AugmentedRecordings augment_recordings(const AugmentationOptions& options,
                                       const std::vector<formats::Recording>& recordings) {
  using Device = std::pair<std::string, std::string>;
  std::map<Device, std::vector<std::size_t>> by_device;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    by_device[{recordings[i].metadata.subject, recordings[i].metadata.device_id}].push_back(i);
  }
  core::nn::Rng rng(options.seed);
  AugmentedRecordings out;
  for (std::size_t copy = 1; copy <= options.copies; ++copy) {
    for (const auto& [device, members] : by_device) {
      DeviceAlteration alteration{device.first, device.second, copy, {}, 0.0, 1.0};
      for (double& deg : alteration.turn_deg) {
        deg = options.rotation_deg * (2.0 * rng.uniform() - 1.0);
      }
      if (!options.source_rates_hz.empty()) {
        alteration.source_rate_hz = options.source_rates_hz[rng.below(options.source_rates_hz.size())];
      }
      if (options.time_stretch_percent > 0.0) {  // drawn last: the other draws stay as without it
        alteration.duration_factor = 1.0 + options.time_stretch_percent / 100.0 * (2.0 * rng.uniform() - 1.0);
      }
      for (const std::size_t i : members) {
        formats::Recording r = recordings[i];
        for (std::size_t axis = 0; axis < import::kShankAxes; ++axis) {
          if (alteration.turn_deg[axis] != 0.0) {
            import::turn_sensor(r, axis, alteration.turn_deg[axis]);
          }
        }
        if (alteration.duration_factor != 1.0) {
          import::stretch_time(r, alteration.duration_factor);
        }
        if (alteration.source_rate_hz > 0.0) {
          import::sample_sensor_at(r, alteration.source_rate_hz);
        }
        r.metadata.device_id += "+copy" + std::to_string(copy);
        out.recordings.push_back(std::move(r));
        out.source_index.push_back(i);
      }
      out.alterations.push_back(alteration);
    }
  }
  return out;
}

}  // namespace gaitdds::offline::training
