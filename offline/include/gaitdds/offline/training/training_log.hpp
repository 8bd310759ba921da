#pragma once

// The per-epoch training log gait-train writes as it trains
// (docs/training.md#training-log): a CSV of EpochReport rows.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitdds/offline/training/trainer.hpp"

namespace gaitdds::offline::training {

class TrainingLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends one line per epoch and flushes it, so that an interrupted run keeps
// every finished epoch. The constructor throws TrainingLogError naming the
// file; add() says whether the line was written (a full disk must not stop a
// training), and error() why not.
class TrainingLogWriter {
 public:
  explicit TrainingLogWriter(const std::filesystem::path& path);
  [[nodiscard]] bool add(const EpochReport& report);
  [[nodiscard]] std::string error() const;

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

// Throws TrainingLogError naming the file, line and column.
[[nodiscard]] std::vector<EpochReport> read_training_log(const std::filesystem::path& path);

}  // namespace gaitdds::offline::training
