#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gaitdds/core/signal/mounting.hpp"
#include "gaitdds/offline/formats/recording.hpp"
#include "gaitdds/offline/realtime_names.hpp"

namespace gaitdds::offline::formats::hugadb {

// HuGaDB v1 (Chereshnev & Kertész-Farkas 2017), as described in
// ../shared/data/hugadb/README.md: 56.35 Hz, raw int16 counts, ±2 g
// accelerometers and ±2000 °/s gyroscopes, per-sample activity ids.
inline constexpr double kSampleRateHz = 56.35;
inline constexpr double kAccCountsPerG = 16384.0;
inline constexpr double kGyroDegPerSecondPerCount = 2000.0 / 32768.0;
// A channel with more samples than this at full scale is one of the ×10
// amplified gyroscopes (or clips for another reason): not usable.
inline constexpr double kMaxGyroClippedFraction = 0.005;

enum class Activity : int {
  Walking = 1,
  Running = 2,
  GoingUp = 3,
  GoingDown = 4,
  Sitting = 5,
  SittingDown = 6,
  StandingUp = 7,
  Standing = 8,
  Bicycling = 9,
  UpByElevator = 10,
  DownByElevator = 11,
  SittingInCar = 12
};
// LW, SA, SD for walking and stairs, NW for the rest.
[[nodiscard]] ModeLabel mode_of(Activity activity);

// The shank sensors hang with x down the shank, z out of the shin and y to
// the subject's left on both legs: the mounting is the same for both.
[[nodiscard]] signal::MountingConfig shank_mounting();

struct File {
  std::filesystem::path path;
  std::vector<std::string> columns;
  std::vector<std::vector<int>> values;  // [column][sample]
  [[nodiscard]] std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
  // Throws RecordingError "<file>: missing column <name>".
  [[nodiscard]] const std::vector<int>& column(const std::string& name) const;
};

// Throws RecordingError naming file, line and column on the first problem.
[[nodiscard]] File read_file(const std::filesystem::path& path);

// One IMU in its own sensor frame, SI units. A sample is at full scale when
// any axis reads the int16 limit (±2 g, ±2000 °/s): clipped.
struct SensorData {
  std::vector<signal::Vec3> acc_mps2;
  std::vector<signal::Vec3> gyro_radps;
  std::vector<bool> acc_at_full_scale;
  std::vector<bool> gyro_at_full_scale;
  [[nodiscard]] double gyro_clipped_fraction() const;
};
// sensor: "rf", "lf", "rs", "ls", "rt" or "lt" (the column names' infix).
[[nodiscard]] SensorData sensor_data(const File& file, const std::string& sensor);

// One shank ("left" or "right") in the shank frame of docs/conventions.md, SI units.
struct ShankData {
  std::vector<signal::Vec3> acc_mps2;
  std::vector<signal::Vec3> gyro_radps;
  std::vector<Activity> activity;
  std::vector<bool> acc_at_full_scale;
  double gyro_clipped_fraction = 0.0;  // samples with any gyro axis at full scale
};
[[nodiscard]] ShankData shank_data(const File& file, const std::string& side);

// corrupted_gyro.tsv: file name → sensors ("right_shank", ...) whose gyroscope
// is known to be amplified. Throws RecordingError naming file and line.
using CorruptionList = std::map<std::string, std::vector<std::string>>;
[[nodiscard]] CorruptionList read_corruption_list(const std::filesystem::path& path);
// sensor as in the list's header: "right_shank", "left_foot", ...
[[nodiscard]] bool is_listed_corrupt(const CorruptionList& list, const std::filesystem::path& file,
                                     const std::string& sensor);

// The HuGaDB_v1_*.txt files in <root>/Data of the given subjects (all if
// empty), sorted. Throws RecordingError if <root>/Data is not a folder.
[[nodiscard]] std::vector<std::filesystem::path> data_files(const std::filesystem::path& root,
                                                            const std::set<int>& subjects);

// "HuGaDB_v1_various_06_12.txt" → 6; -1 if the name does not follow the pattern.
[[nodiscard]] int subject_of(const std::filesystem::path& file);

}  // namespace gaitdds::offline::formats::hugadb
