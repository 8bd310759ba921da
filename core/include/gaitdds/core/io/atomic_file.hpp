#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace gaitdds::core::io {

// "<file>: cannot write" or "<file>: cannot rename <partial>: <reason>".
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes <path>.partial with `write`, then renames it over `path`, so a
// reader never sees half a file and a crash never destroys the old one.
// Throws FileWriteError naming the file.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace gaitdds::core::io
