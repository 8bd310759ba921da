#include "gaitdds/offline/formats/estimate_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string_view>

#include "csv_fields.hpp"
#include "gaitdds/core/io/atomic_file.hpp"

namespace gaitdds::offline::formats {

namespace {

constexpr std::array<const char*, 15> kColumns = {"time_s",        "seq",
                                                  "phase_percent", "phase_x",
                                                  "phase_y",       "slope_deg",
                                                  "phase_status",  "phase_failed_checks",
                                                  "mode",          "p_lw",
                                                  "p_sa",          "p_sd",
                                                  "mode_status",   "mode_failed_checks",
                                                  "answer_age_ms"};
constexpr std::array<const char*, 3> kModeNames = {"LW", "SA", "SD"};

bool is_status_name(std::string_view text) {
  return text.empty() ||
         std::find(kEstimateStatusNames.begin(), kEstimateStatusNames.end(), text) != kEstimateStatusNames.end();
}

// One data line; errors name the file, line and column.
class Fields {
 public:
  Fields(const std::string& path, std::size_t line_number, std::string_view line)
      : path_(path), line_number_(line_number), fields_(csv::split_commas(line)) {
    if (fields_.size() != kColumns.size()) {
      throw EstimateTableError(path_ + ":" + std::to_string(line_number_) + ": " + std::to_string(fields_.size()) +
                               " fields, expected " + std::to_string(kColumns.size()));
    }
  }
  [[nodiscard]] double number(std::size_t c) const {
    const std::optional<double> value = csv::parse_number(fields_[c]);
    if (!value) {
      throw error(c, "'" + std::string(fields_[c]) + "' is not a number");
    }
    return *value;
  }
  // A whole number in [0, max].
  [[nodiscard]] double count(std::size_t c, double max) const {
    const double value = number(c);
    if (!(value >= 0.0 && value <= max && std::floor(value) == value)) {
      throw error(c, "'" + std::string(fields_[c]) + "' is not a whole number from 0 to " +
                         std::to_string(static_cast<long long>(max)));
    }
    return value;
  }
  [[nodiscard]] std::string status(std::size_t c) const {
    if (!is_status_name(fields_[c])) {
      throw error(c, "'" + std::string(fields_[c]) + "' is not an estimate status (valid, not_walking, ...)");
    }
    return std::string(fields_[c]);
  }
  [[nodiscard]] int mode(std::size_t c) const {
    if (fields_[c].empty()) {
      return -1;
    }
    const auto* name = std::find(kModeNames.begin(), kModeNames.end(), fields_[c]);
    if (name == kModeNames.end()) {
      throw error(c, "'" + std::string(fields_[c]) + "' is not LW, SA, SD or empty");
    }
    return static_cast<int>(name - kModeNames.begin());
  }

 private:
  [[nodiscard]] EstimateTableError error(std::size_t c, const std::string& what) const {
    return EstimateTableError(path_ + ":" + std::to_string(line_number_) + ":" + std::to_string(c + 1) + " (" +
                              kColumns[c] + "): " + what);
  }
  const std::string& path_;
  std::size_t line_number_;
  std::vector<std::string_view> fields_;
};

RecordedAnswer parse_row(const Fields& f) {
  RecordedAnswer a;
  a.time_s = f.number(0);
  a.seq = static_cast<std::uint32_t>(f.count(1, 4294967295.0));
  a.phase_percent = f.number(2);
  a.phase_x = f.number(3);
  a.phase_y = f.number(4);
  a.slope_deg = f.number(5);
  a.phase_status = f.status(6);
  a.phase_failed_checks = static_cast<std::uint16_t>(f.count(7, 65535.0));
  a.mode = f.mode(8);
  a.probabilities = {f.number(9), f.number(10), f.number(11)};
  a.mode_status = f.status(12);
  a.mode_failed_checks = static_cast<std::uint16_t>(f.count(13, 65535.0));
  a.answer_age_ms = f.number(14);
  return a;
}

}  // namespace

void write_estimate_table(const EstimateTable& table, const std::filesystem::path& csv_path) {
  core::io::write_file_atomically(csv_path, [&](std::ostream& out) {
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      out << (c ? "," : "") << kColumns[c];
    }
    out << '\n';
    std::string line;
    for (const RecordedAnswer& a : table.rows) {
      line.clear();
      csv::append_number(line, a.time_s);
      line.erase(0, 1);  // no comma before the first field
      line += ',' + std::to_string(a.seq);
      for (const double v : {a.phase_percent, a.phase_x, a.phase_y, a.slope_deg}) {
        csv::append_number(line, v);
      }
      line += ',' + a.phase_status + ',' + std::to_string(a.phase_failed_checks) + ',';
      line += a.mode >= 0 && a.mode < 3 ? kModeNames[static_cast<std::size_t>(a.mode)] : "";
      for (const double p : a.probabilities) {
        csv::append_number(line, p);
      }
      line += ',' + a.mode_status + ',' + std::to_string(a.mode_failed_checks);
      csv::append_number(line, a.answer_age_ms);
      out << line << '\n';
    }
  });
}

EstimateTable read_estimate_table(const std::filesystem::path& csv_path) {
  const std::string p = csv_path.string();
  std::ifstream in;
  if (const auto error = csv::open_table(
          csv_path, kColumns, "not a table of recorded estimates (gait-export --estimates writes one)", in)) {
    throw EstimateTableError(*error);
  }
  std::string line;
  EstimateTable table;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (csv::trim(line).empty()) {
      continue;
    }
    table.rows.push_back(parse_row(Fields(p, line_number, line)));
    if (table.rows.size() > 1 && !(table.rows.back().time_s > table.rows[table.rows.size() - 2].time_s)) {
      throw EstimateTableError(p + ":" + std::to_string(line_number) + ":1 (time_s): does not increase");
    }
  }
  return table;
}

}  // namespace gaitdds::offline::formats
