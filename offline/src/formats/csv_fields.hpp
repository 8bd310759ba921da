#pragma once

// The comma-separated text the offline file formats share (recordings,
// recorded estimates, training logs): fields, numbers, unknowns.
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gaitdds::offline::formats::csv {

// Without the spaces around it and a trailing '\r'.
[[nodiscard]] std::string_view trim(std::string_view s);

// The fields of one line, each trimmed.
[[nodiscard]] std::vector<std::string_view> split_commas(std::string_view line);

// Empty, "nan" and "NaN" mean unknown (NaN); anything else must be a number.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

// ",value" in the shortest text that reads back exactly; "," alone for NaN.
void append_number(std::string& line, double value);

// Opens a table whose header line must be exactly `columns`, leaving `in`
// after it. Returns why it cannot be read (one line naming the file, ending
// in `not_this_table` for another header), or nothing.
[[nodiscard]] std::optional<std::string> open_table(const std::filesystem::path& path,
                                                    std::span<const char* const> columns,
                                                    const std::string& not_this_table, std::ifstream& in);

}  // namespace gaitdds::offline::formats::csv
