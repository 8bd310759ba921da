#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitdds::test {

// Numeric CSV with one header line, as written by tests/golden/generate_golden_vectors.py.
// Columns are addressed by header name.
class GoldenCsv {
 public:
  explicit GoldenCsv(const std::string& file_name) {
    const std::string path = std::string(GAITDDS_GOLDEN_DIR) + "/" + file_name;
    std::ifstream in(path);
    if (!in) {
      throw std::runtime_error(path + ": cannot open golden vector file");
    }
    std::string line;
    std::getline(in, line);
    for (const auto& name : split(line)) {
      index_[name] = names_.size();
      names_.push_back(name);
    }
    while (std::getline(in, line)) {
      rows_.push_back(line);
    }
  }

  [[nodiscard]] std::size_t rows() const { return rows_.size(); }
  [[nodiscard]] std::vector<std::string> row_text(std::size_t r) const { return split(rows_.at(r)); }

  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    const std::size_t c = index_.at(name);
    std::vector<double> values;
    values.reserve(rows_.size());
    for (const auto& row : rows_) {
      values.push_back(std::stod(split(row).at(c)));
    }
    return values;
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) {
      fields.push_back(field);
    }
    return fields;
  }

  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::string> rows_;
};

}  // namespace gaitdds::test
