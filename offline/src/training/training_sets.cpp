#include "gaitdds/offline/training/training_sets.hpp"

#include <stdexcept>

#include "gaitdds/offline/formats/recording.hpp"

namespace gaitdds::offline::training {

std::vector<LabelledWindows> load_labelled_windows(const TrainConfig& config,
                                                   const std::vector<std::filesystem::path>& paths,
                                                   const char* set_name, const SetReport& report,
                                                   const AugmentationOptions& augmentation) {
  const auto say = [&](const std::string& line) {
    if (report) {
      report(line);
    }
  };
  std::vector<formats::Recording> recordings;
  for (const auto& path : paths) {
    recordings.push_back(formats::read_recording(path));
    const formats::Recording& recording = recordings.back();
    for (const auto& column : recording.ignored_columns) {
      say("  note: " + path.string() + ": column " + column + " is not used");
    }
    if (recording.metadata.sample_rate_hz != config.features.sample_rate_hz) {
      throw std::runtime_error(path.string() + ": sample_rate_hz " + std::to_string(recording.metadata.sample_rate_hz) +
                               " differs from the configuration's " + std::to_string(config.features.sample_rate_hz));
    }
  }
  std::vector<std::filesystem::path> sources = paths;  // the file each recording came from
  std::vector<std::string> names;
  for (const auto& path : paths) {
    names.push_back(path.string());
  }
  if (augmentation.any()) {
    AugmentedRecordings copies = augment_recordings(augmentation, recordings);
    for (const DeviceAlteration& alteration : copies.alterations) {
      say("  augment    " + alteration.describe());
    }
    for (std::size_t k = 0; k < copies.recordings.size(); ++k) {
      const std::filesystem::path& source = paths[copies.source_index[k]];
      sources.push_back(source);
      names.push_back(source.string() + " as " + copies.recordings[k].metadata.device_id);
      recordings.push_back(std::move(copies.recordings[k]));
    }
  }
  const auto min_samples = static_cast<std::size_t>(config.min_level_walking_s * config.features.sample_rate_hz);
  const std::vector<signal::NormalizationStats> stats = set_normalization_of_files(
      recordings, sources, config.features, config.normalization_margin_samples, min_samples, config.normalization);
  std::vector<LabelledWindows> set;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    set.push_back(window_recording(recordings[i], config.features, stats[i], config.normalization_margin_samples));
    char line[64];
    std::snprintf(line, sizeof line, "  %-10s ", set_name);
    say(line + names[i] + ": " + std::to_string(recordings[i].size()) + " samples, " +
        std::to_string(set.back().windows.rows()) + " windows");
  }
  return set;
}

TrainingSets load_training_sets(const TrainConfig& config, const SetReport& report) {
  const auto train = load_labelled_windows(config, config.train, "train", report, config.augmentation);
  Dataset train_set = make_dataset(config.kind(), train, config.skip_near_mode_change, config.mode_balancing());
  if (config.validation.empty()) {
    return {std::move(train_set), Dataset{}};
  }
  const auto validation = load_labelled_windows(config, config.validation, "validation", report, {});
  // Weighted, the validation loss weighs each mode the same too; thinning throws data away, so never there.
  const ModeBalancing validation_balancing = config.weight_modes ? ModeBalancing::Weight : ModeBalancing::None;
  return {std::move(train_set),
          make_dataset(config.kind(), validation, config.skip_near_mode_change, validation_balancing)};
}

}  // namespace gaitdds::offline::training
