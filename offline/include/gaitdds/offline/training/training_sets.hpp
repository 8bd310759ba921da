#pragma once

// A configuration's recordings → the data sets the trainer takes: each
// recording read, normalised by the level walking of its scope, windowed.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gaitdds/offline/training/dataset.hpp"
#include "gaitdds/offline/training/train_config.hpp"
#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::offline::training {

// Progress lines ("train  a.csv: 12000 samples, 11941 windows", notes on
// unused columns) go to `report`, which may be empty.
using SetReport = std::function<void(const std::string& line)>;

// The recordings, then (with `augmentation`) their altered copies, each
// windowed. Throws std::runtime_error naming the file for a recording that
// cannot be read, whose sample rate is not the configuration's, or whose
// scope has too little level walking.
[[nodiscard]] std::vector<LabelledWindows> load_labelled_windows(const TrainConfig& config,
                                                                 const std::vector<std::filesystem::path>& paths,
                                                                 const char* set_name, const SetReport& report,
                                                                 const AugmentationOptions& augmentation);

struct TrainingSets {
  Dataset train, validation;
};

// config.train and config.validation as make_dataset makes them (balancing
// and augmenting only the training set).
[[nodiscard]] TrainingSets load_training_sets(const TrainConfig& config, const SetReport& report);

}  // namespace gaitdds::offline::training
