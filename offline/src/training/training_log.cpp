#include "gaitdds/offline/training/training_log.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

#include "../formats/csv_fields.hpp"

namespace gaitdds::offline::training {

namespace {

constexpr std::array<const char*, 6> kColumns = {"epoch",      "train_loss",           "validation_loss",
                                                 "best_epoch", "best_validation_loss", "seconds"};

std::string reason() { return errno != 0 ? std::strerror(errno) : "the stream failed"; }

}  // namespace

TrainingLogWriter::TrainingLogWriter(const std::filesystem::path& path) : path_(path), out_(path) {
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    out_ << (c ? "," : "") << kColumns[c];
  }
  out_ << '\n' << std::flush;
  if (!out_) {
    throw TrainingLogError(path_.string() + ": cannot write the training log: " + reason());
  }
}

bool TrainingLogWriter::add(const EpochReport& r) {
  errno = 0;
  out_ << r.epoch << ',' << r.train_loss << ',' << r.validation_loss << ',' << r.best_epoch << ','
       << r.best_validation_loss << ',' << r.seconds << '\n'
       << std::flush;
  return static_cast<bool>(out_);
}

std::string TrainingLogWriter::error() const { return path_.string() + ": cannot write the training log: " + reason(); }

std::vector<EpochReport> read_training_log(const std::filesystem::path& path) {
  const std::string p = path.string();
  std::ifstream in;
  if (const auto error = formats::csv::open_table(
          path, kColumns, "not a training log (gait-train writes one: epoch,train_loss,...)", in)) {
    throw TrainingLogError(*error);
  }
  std::string line;
  std::vector<EpochReport> log;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (formats::csv::trim(line).empty()) {
      continue;
    }
    const std::vector<std::string_view> fields = formats::csv::split_commas(line);
    if (fields.size() != kColumns.size()) {
      throw TrainingLogError(p + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                             " fields, expected " + std::to_string(kColumns.size()));
    }
    std::array<double, kColumns.size()> v{};
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::optional<double> value = formats::csv::parse_number(fields[c]);
      const bool epoch_column = c == 0 || c == 3;
      const bool validation_column = c == 2 || c == 4;  // nan: trained without a validation set
      const bool usable = value && (!std::isnan(*value) || validation_column) &&
                          (!epoch_column || (*value >= 1.0 && std::floor(*value) == *value));
      if (!usable) {
        throw TrainingLogError(p + ":" + std::to_string(line_number) + ":" + std::to_string(c + 1) + " (" +
                               kColumns[c] + "): '" + std::string(fields[c]) + "' is not " +
                               (epoch_column ? "an epoch number" : "a number"));
      }
      v[c] = *value;
    }
    log.push_back({static_cast<std::size_t>(v[0]), v[1], v[2], static_cast<std::size_t>(v[3]), v[4], v[5]});
  }
  if (log.empty()) {
    throw TrainingLogError(p + ":2: no epochs after the header");
  }
  return log;
}

}  // namespace gaitdds::offline::training
