#include "gaitdds/offline/formats/hugadb.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace gaitdds::offline::formats::hugadb {

namespace {

constexpr int kFullScaleCounts = 32000;  // int16 full scale, with room for the sensor's own rounding

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, '\t')) {
    if (!field.empty() && field.back() == '\r') {
      field.pop_back();
    }
    fields.push_back(field);
  }
  while (!fields.empty() && fields.back().empty()) {
    fields.pop_back();
  }
  return fields;
}

[[noreturn]] void fail(const std::filesystem::path& path, std::size_t line, const std::string& problem) {
  throw RecordingError(path.string() + ":" + std::to_string(line) + ": " + problem);
}

}  // namespace

ModeLabel mode_of(Activity activity) {
  switch (activity) {
    case Activity::Walking:
      return ModeLabel::LevelWalking;
    case Activity::GoingUp:
      return ModeLabel::StairAscent;
    case Activity::GoingDown:
      return ModeLabel::StairDescent;
    default:
      return ModeLabel::NotWalking;
  }
}

signal::MountingConfig shank_mounting() { return signal::MountingConfig::from_text("+z", "-x", "-y"); }

const std::vector<int>& File::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    throw RecordingError(path.string() + ": missing column " + name);
  }
  return values[static_cast<std::size_t>(it - columns.begin())];
}

File read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw RecordingError(path.string() + ": cannot open HuGaDB file");
  }
  File file;
  file.path = path;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line.front() == '#') {
      continue;
    }
    const std::vector<std::string> fields = split_tabs(line);
    if (file.columns.empty()) {
      file.columns = fields;
      file.values.assign(fields.size(), {});
      if (std::find(fields.begin(), fields.end(), "act") == fields.end()) {
        fail(path, line_number, "header has no 'act' column (is this a HuGaDB v1 file?)");
      }
      continue;
    }
    if (fields.size() != file.columns.size()) {
      fail(path, line_number,
           std::to_string(fields.size()) + " fields, the header has " + std::to_string(file.columns.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      int value = 0;
      const char* begin = fields[c].data();
      const char* end = begin + fields[c].size();
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      if (ec != std::errc{} || ptr != end) {
        throw RecordingError(path.string() + ":" + std::to_string(line_number) + ":" + std::to_string(c + 1) + " (" +
                             file.columns[c] + "): '" + fields[c] + "' is not an integer");
      }
      file.values[c].push_back(value);
    }
  }
  if (file.columns.empty()) {
    fail(path, line_number, "no header line");
  }
  return file;
}

double SensorData::gyro_clipped_fraction() const {
  if (gyro_at_full_scale.empty()) {
    return 0.0;
  }
  const auto clipped = std::count(gyro_at_full_scale.begin(), gyro_at_full_scale.end(), true);
  return static_cast<double>(clipped) / static_cast<double>(gyro_at_full_scale.size());
}

SensorData sensor_data(const File& file, const std::string& sensor) {
  std::array<const std::vector<int>*, 3> acc{};
  std::array<const std::vector<int>*, 3> gyro{};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    acc[a] = &file.column("acc_" + sensor + "_" + axis);
    gyro[a] = &file.column("gyro_" + sensor + "_" + axis);
  }
  SensorData data;
  for (std::size_t i = 0; i < file.size(); ++i) {
    signal::Vec3 a{};
    signal::Vec3 g{};
    bool acc_full = false;
    bool gyro_full = false;
    for (std::size_t k = 0; k < 3; ++k) {
      a[k] = (*acc[k])[i] / kAccCountsPerG * 9.81;
      g[k] = (*gyro[k])[i] * kGyroDegPerSecondPerCount * std::numbers::pi / 180.0;
      acc_full = acc_full || std::abs((*acc[k])[i]) >= kFullScaleCounts;
      gyro_full = gyro_full || std::abs((*gyro[k])[i]) >= kFullScaleCounts;
    }
    data.acc_mps2.push_back(a);
    data.gyro_radps.push_back(g);
    data.acc_at_full_scale.push_back(acc_full);
    data.gyro_at_full_scale.push_back(gyro_full);
  }
  return data;
}

ShankData shank_data(const File& file, const std::string& side) {
  if (side != "left" && side != "right") {
    throw RecordingError(file.path.string() + ": side must be left or right, got '" + side + "'");
  }
  SensorData sensor = sensor_data(file, side == "left" ? "ls" : "rs");
  const signal::MountingConfig mounting = shank_mounting();
  const std::vector<int>& act = file.column("act");
  ShankData data;
  data.gyro_clipped_fraction = sensor.gyro_clipped_fraction();
  data.acc_at_full_scale = std::move(sensor.acc_at_full_scale);
  for (std::size_t i = 0; i < file.size(); ++i) {
    data.acc_mps2.push_back(mounting.to_shank_frame(sensor.acc_mps2[i]));
    data.gyro_radps.push_back(mounting.to_shank_frame(sensor.gyro_radps[i]));
    if (act[i] < 1 || act[i] > 12) {
      throw RecordingError(file.path.string() + ": act: " + std::to_string(act[i]) + " at sample " + std::to_string(i) +
                           " is not an activity id 1-12");
    }
    data.activity.push_back(static_cast<Activity>(act[i]));
  }
  return data;
}

CorruptionList read_corruption_list(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw RecordingError(path.string() + ": cannot open the corrupted-gyroscope list");
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_tabs(line);
  if (header.empty() || header.front() != "file") {
    fail(path, 1, "header must start with 'file'");
  }
  CorruptionList list;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> fields = split_tabs(line);
    if (fields.empty()) {
      continue;
    }
    if (fields.size() != header.size()) {
      fail(path, line_number,
           std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    std::vector<std::string>& sensors = list[fields[0]];
    for (std::size_t c = 1; c < fields.size(); ++c) {
      if (fields[c] == "corrupted") {
        sensors.push_back(header[c]);
      } else if (fields[c] != "ok") {
        fail(path, line_number, header[c] + ": '" + fields[c] + "' is neither ok nor corrupted");
      }
    }
  }
  return list;
}

bool is_listed_corrupt(const CorruptionList& list, const std::filesystem::path& file, const std::string& sensor) {
  const auto it = list.find(file.filename().string());
  if (it == list.end()) {
    return false;
  }
  return std::find(it->second.begin(), it->second.end(), sensor) != it->second.end();
}

std::vector<std::filesystem::path> data_files(const std::filesystem::path& root, const std::set<int>& subjects) {
  const std::filesystem::path data_dir = root / "Data";
  if (!std::filesystem::is_directory(data_dir)) {
    throw RecordingError(data_dir.string() + ": not a directory (expected HuGaDB's Data/ folder)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir)) {
    const auto& p = entry.path();
    if (p.extension() == ".txt" && p.filename().string().starts_with("HuGaDB_v1_") &&
        (subjects.empty() || subjects.contains(subject_of(p)))) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

int subject_of(const std::filesystem::path& file) {
  // HuGaDB_v1_<activity>_<subject>_<counter>.txt
  const std::string name = file.stem().string();
  const auto last = name.rfind('_');
  if (last == std::string::npos || last == 0) {
    return -1;
  }
  const auto before = name.rfind('_', last - 1);
  if (before == std::string::npos) {
    return -1;
  }
  int subject = -1;
  const char* begin = name.data() + before + 1;
  const char* end = name.data() + last;
  const auto [ptr, ec] = std::from_chars(begin, end, subject);
  return ec == std::errc{} && ptr == end ? subject : -1;
}

}  // namespace gaitdds::offline::formats::hugadb
