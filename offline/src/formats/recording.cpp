#include "gaitdds/offline/formats/recording.hpp"

#include "csv_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <string_view>

namespace gaitdds::offline::formats {

namespace {

using csv::append_number;
using csv::parse_number;
using csv::split_commas;
using csv::trim;

// Why a stream failed, from errno (e.g. "No such file or directory", "No space left on device").
std::string io_failure_reason() { return errno != 0 ? std::strerror(errno) : "the stream failed"; }

constexpr std::array<const char*, 7> kRequiredColumns = {
    "time_s",          "acc_anterior_mps2",   "acc_proximal_mps2",
    "acc_right_mps2",  "gyro_anterior_radps", "gyro_proximal_radps",
    "gyro_right_radps"};
constexpr std::array<const char*, 3> kContactColumns = {"heel_force", "ball_force", "toe_force"};
constexpr std::array<const char*, 4> kLabelColumns = {"phase_percent", "slope_deg", "mode", "button"};

void write_metadata(const RecordingMetadata& m, const std::filesystem::path& path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "gaitdds-recording";
  out << YAML::Key << "format_version" << YAML::Value << 1;
  out << YAML::Key << "device_id" << YAML::Value << m.device_id;
  out << YAML::Key << "side" << YAML::Value << m.side;
  out << YAML::Key << "subject" << YAML::Value << m.subject;
  out << YAML::Key << "sample_rate_hz" << YAML::Value << m.sample_rate_hz;
  out << YAML::Key << "source" << YAML::Value << m.source;
  out << YAML::Key << "mounting" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "anterior" << YAML::Value << m.mounting.anterior().to_string();
  out << YAML::Key << "proximal" << YAML::Value << m.mounting.proximal().to_string();
  out << YAML::Key << "right" << YAML::Value << m.mounting.right().to_string();
  out << YAML::EndMap << YAML::EndMap;
  errno = 0;
  std::ofstream file(path);
  file << out.c_str() << "\n";
  file.flush();
  if (!file) {
    throw RecordingError(path.string() + ": cannot write recording metadata: " + io_failure_reason());
  }
}

RecordingMetadata read_metadata(const std::filesystem::path& path) {
  const std::string p = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(p);
  } catch (const YAML::BadFile&) {
    throw RecordingError(p + ": cannot open recording metadata (every CSV needs its .yaml beside it)");
  } catch (const YAML::Exception& e) {
    throw RecordingError(p + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const auto field = [&](const char* name) {
    if (!root.IsMap() || !root[name]) {
      throw RecordingError(p + ": " + name + ": missing");
    }
    return root[name];
  };
  const auto text = [&](const char* name) {
    try {
      return field(name).as<std::string>();
    } catch (const YAML::Exception&) {
      throw RecordingError(p + ": " + name + ": must be text");
    }
  };
  if (text("format") != "gaitdds-recording") {
    throw RecordingError(p + ": format: must be gaitdds-recording");
  }
  RecordingMetadata m;
  try {
    if (field("format_version").as<int>() != 1) {
      throw RecordingError(p + ": format_version: unknown version (this gaitdds reads 1)");
    }
    m.sample_rate_hz = field("sample_rate_hz").as<double>();
  } catch (const YAML::Exception&) {
    throw RecordingError(p + ": format_version and sample_rate_hz must be numbers");
  }
  if (!(m.sample_rate_hz > 0.0)) {
    throw RecordingError(p + ": sample_rate_hz: must be > 0");
  }
  m.device_id = text("device_id");
  m.side = text("side");
  if (m.side != "left" && m.side != "right") {
    throw RecordingError(p + ": side: must be left or right, got '" + m.side + "'");
  }
  m.subject = text("subject");
  m.source = root["source"] ? text("source") : std::string();
  const YAML::Node mounting = field("mounting");
  try {
    m.mounting =
        signal::MountingConfig::from_text(mounting["anterior"].as<std::string>(),
                                          mounting["proximal"].as<std::string>(), mounting["right"].as<std::string>());
  } catch (const YAML::Exception&) {
    throw RecordingError(
        p + ": mounting: needs anterior, proximal and right, e.g. {anterior: +x, proximal: +y, right: +z}");
  } catch (const std::invalid_argument& e) {
    throw RecordingError(p + ": mounting: " + e.what());
  }
  return m;
}

}  // namespace

const char* to_string(ModeLabel mode) {
  switch (mode) {
    case ModeLabel::LevelWalking:
      return "LW";
    case ModeLabel::StairAscent:
      return "SA";
    case ModeLabel::StairDescent:
      return "SD";
    case ModeLabel::NotWalking:
      return "NW";
    case ModeLabel::Unlabelled:
      break;
  }
  return "";
}

std::optional<ModeLabel> parse_mode_label(std::string_view text) {
  for (const ModeLabel m : {ModeLabel::LevelWalking, ModeLabel::StairAscent, ModeLabel::StairDescent,
                            ModeLabel::NotWalking, ModeLabel::Unlabelled}) {
    if (text == to_string(m)) {
      return m;
    }
  }
  return std::nullopt;
}

std::vector<signal::SagittalSample> Recording::sagittal() const {
  std::vector<signal::SagittalSample> samples(size());
  for (std::size_t i = 0; i < size(); ++i) {
    samples[i] = signal::SagittalSample::from_shank_frame(acc_mps2[i], gyro_radps[i]);
  }
  return samples;
}

void Recording::validate() const {
  const std::size_t n = size();
  const bool contact_ok = heel_force.empty()
                              ? ball_force.empty() && toe_force.empty()
                              : heel_force.size() == n && ball_force.size() == n && toe_force.size() == n;
  if (acc_mps2.size() != n || gyro_radps.size() != n || phase_percent.size() != n || slope_deg.size() != n ||
      mode.size() != n || !contact_ok || (!button.empty() && button.size() != n)) {
    throw std::invalid_argument("recording: columns differ in length");
  }
}

std::filesystem::path metadata_path_for(const std::filesystem::path& csv_path) {
  std::filesystem::path p = csv_path;
  return p.replace_extension(".yaml");
}

void write_recording(const Recording& r, const std::filesystem::path& csv_path) {
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    throw RecordingError(csv_path.string() + ": " + e.what());
  }
  errno = 0;
  std::ofstream out(csv_path);
  if (!out) {
    throw RecordingError(csv_path.string() + ": cannot write recording: " + io_failure_reason());
  }
  std::string header =
      "time_s,acc_anterior_mps2,acc_proximal_mps2,acc_right_mps2,gyro_anterior_radps,"
      "gyro_proximal_radps,gyro_right_radps";
  if (r.has_contact()) {
    header += ",heel_force,ball_force,toe_force";
  }
  out << header << ",phase_percent,slope_deg,mode" << (r.button.empty() ? "" : ",button") << "\n";
  std::string line;
  for (std::size_t i = 0; i < r.size(); ++i) {
    line.clear();
    append_number(line, r.time_s[i]);
    line.erase(0, 1);  // no comma before the first field
    for (const double v : r.acc_mps2[i]) {
      append_number(line, v);
    }
    for (const double v : r.gyro_radps[i]) {
      append_number(line, v);
    }
    if (r.has_contact()) {
      append_number(line, r.heel_force[i]);
      append_number(line, r.ball_force[i]);
      append_number(line, r.toe_force[i]);
    }
    append_number(line, r.phase_percent[i]);
    append_number(line, r.slope_deg[i]);
    line += ',';
    line += to_string(r.mode[i]);
    if (!r.button.empty()) {
      line += ',';
      line += to_string(r.button[i]);
    }
    line += '\n';
    out << line;
  }
  out.flush();
  if (!out) {
    throw RecordingError(csv_path.string() + ": cannot write recording: " + io_failure_reason());
  }
  write_metadata(r.metadata, metadata_path_for(csv_path));
}

namespace {

// The header line of a recording: which column holds which field.
struct CsvHeader {
  std::size_t columns = 0;
  std::map<std::string, std::size_t> index;
  bool has_contact = false;

  [[nodiscard]] bool has(const char* name) const { return index.contains(name); }
};

CsvHeader read_header(const std::string& line, const std::string& p, std::vector<std::string>& ignored_columns) {
  const std::vector<std::string_view> fields = split_commas(line);
  CsvHeader header;
  header.columns = fields.size();
  for (std::size_t c = 0; c < fields.size(); ++c) {
    if (!header.index.emplace(std::string(fields[c]), c).second) {
      throw RecordingError(p + ":1:" + std::to_string(c + 1) + ": column " + std::string(fields[c]) + " appears twice");
    }
  }
  for (const char* name : kRequiredColumns) {
    if (!header.has(name)) {
      throw RecordingError(p + ":1: missing column " + name);
    }
  }
  header.has_contact = header.has(kContactColumns[0]);
  for (const char* name : kContactColumns) {
    if (header.has(name) != header.has_contact) {
      throw RecordingError(p + ":1: heel_force, ball_force and toe_force come together; " + name + " is missing");
    }
  }
  for (const std::string_view name : fields) {
    const auto known = [&](const auto& names) {
      return std::find_if(names.begin(), names.end(), [&](const char* n) { return name == n; }) != names.end();
    };
    if (!known(kRequiredColumns) && !known(kContactColumns) && !known(kLabelColumns)) {
      ignored_columns.emplace_back(name);
    }
  }
  return header;
}

// One data line, its fields read by column name; errors name file, line and column.
class CsvRow {
 public:
  CsvRow(const CsvHeader& header, const std::string& p, std::size_t line_number, const std::string& line)
      : header_(header), p_(p), line_number_(line_number), fields_(split_commas(line)) {
    if (fields_.size() != header.columns) {
      throw RecordingError(where() + ": " + std::to_string(fields_.size()) + " fields, the header has " +
                           std::to_string(header.columns));
    }
  }

  // NaN is allowed unless `required`.
  [[nodiscard]] double number(const char* name, bool required) const {
    const std::size_t c = header_.index.at(name);
    const std::optional<double> value = parse_number(fields_[c]);
    if (!value || (required && std::isnan(*value))) {
      throw RecordingError(where(c, name) + "'" + std::string(fields_[c]) + "' is not a number");
    }
    return *value;
  }
  [[nodiscard]] double optional_number(const char* name) const {
    return header_.has(name) ? number(name, false) : std::numeric_limits<double>::quiet_NaN();
  }
  [[nodiscard]] ModeLabel mode(const char* name) const {
    if (!header_.has(name)) {
      return ModeLabel::Unlabelled;
    }
    const std::size_t c = header_.index.at(name);
    const std::optional<ModeLabel> parsed = parse_mode_label(fields_[c]);
    if (!parsed) {
      throw RecordingError(where(c, name) + "'" + std::string(fields_[c]) + "' is not LW, SA, SD, NW or empty");
    }
    return *parsed;
  }
  [[nodiscard]] std::string where() const { return p_ + ":" + std::to_string(line_number_); }
  [[nodiscard]] std::string where(std::size_t c, const char* name) const {
    return where() + ":" + std::to_string(c + 1) + " (" + name + "): ";
  }
  [[nodiscard]] std::string_view field(const char* name) const { return fields_[header_.index.at(name)]; }

 private:
  const CsvHeader& header_;
  const std::string& p_;
  std::size_t line_number_;
  std::vector<std::string_view> fields_;
};

void append_row(const CsvHeader& header, const CsvRow& row, Recording& r) {
  const double t = row.number("time_s", true);
  if (!r.time_s.empty() && !(t > r.time_s.back())) {
    throw RecordingError(row.where(header.index.at("time_s"), "time_s") + std::string(row.field("time_s")) +
                         " does not increase (time must be strictly monotonic)");
  }
  r.time_s.push_back(t);
  // IMU values may be NaN (a dropped or invalid sample): the pipeline flags them.
  r.acc_mps2.push_back({row.number("acc_anterior_mps2", false), row.number("acc_proximal_mps2", false),
                        row.number("acc_right_mps2", false)});
  r.gyro_radps.push_back({row.number("gyro_anterior_radps", false), row.number("gyro_proximal_radps", false),
                          row.number("gyro_right_radps", false)});
  if (header.has_contact) {
    r.heel_force.push_back(row.number("heel_force", false));
    r.ball_force.push_back(row.number("ball_force", false));
    r.toe_force.push_back(row.number("toe_force", false));
  }
  r.phase_percent.push_back(row.optional_number("phase_percent"));
  r.slope_deg.push_back(row.optional_number("slope_deg"));
  r.mode.push_back(row.mode("mode"));
  if (header.has("button")) {
    r.button.push_back(row.mode("button"));
  }
}

}  // namespace

Recording read_recording(const std::filesystem::path& csv_path) {
  const std::string p = csv_path.string();
  if (!std::filesystem::exists(csv_path)) {
    throw RecordingError(p + ": recording not found");
  }
  Recording r;
  r.metadata = read_metadata(metadata_path_for(csv_path));

  std::ifstream in(csv_path);
  if (!in) {
    throw RecordingError(p + ": cannot open recording");
  }
  std::string line;
  if (!std::getline(in, line)) {
    throw RecordingError(p + ":1: empty file, expected a header line");
  }
  const CsvHeader header = read_header(line, p, r.ignored_columns);
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!trim(line).empty()) {
      append_row(header, CsvRow(header, p, line_number, line), r);
    }
  }
  if (r.size() == 0) {
    throw RecordingError(p + ":2: no samples after the header");
  }
  return r;
}

}  // namespace gaitdds::offline::formats
