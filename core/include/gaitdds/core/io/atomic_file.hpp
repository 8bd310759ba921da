#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace gaitdds::core::io {

// Writes <path>.partial with `write`, then renames it over `path`, so a
// reader never sees half a file and a crash never destroys the old one.
// Returns "" on success, otherwise the one-line reason naming the file.
[[nodiscard]] std::string write_file_atomically(const std::filesystem::path& path,
                                                const std::function<void(std::ostream&)>& write);

}  // namespace gaitdds::core::io
