#include "csv_fields.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace gaitdds::offline::formats::csv {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) {
    s.remove_suffix(1);
  }
  while (!s.empty() && s.front() == ' ') {
    s.remove_prefix(1);
  }
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

std::optional<double> parse_number(std::string_view text) {
  if (text.empty() || text == "nan" || text == "NaN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

void append_number(std::string& line, double value) {
  if (std::isnan(value)) {
    line += ',';
    return;
  }
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  line += ',';
  line.append(buffer.data(), error == std::errc() ? end : buffer.data());
}

std::optional<std::string> open_table(const std::filesystem::path& path, std::span<const char* const> columns,
                                      const std::string& not_this_table, std::ifstream& in) {
  const std::string p = path.string();
  in.open(path);
  if (!in) {
    return p + ": " + (std::filesystem::exists(path) ? "cannot open" : "not found");
  }
  std::string line;
  if (!std::getline(in, line)) {
    return p + ":1: empty file, expected the header line";
  }
  const std::vector<std::string_view> header = split_commas(line);
  if (!std::equal(header.begin(), header.end(), columns.begin(), columns.end())) {
    return p + ":1: " + not_this_table;
  }
  return std::nullopt;
}

}  // namespace gaitdds::offline::formats::csv
