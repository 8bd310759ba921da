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

// Writes <path>.partial with `write`, fsyncs it, renames it over `path` and
// fsyncs the folder, so a reader never sees half a file, a crash never
// destroys the old one and a power cut after the call returns keeps the new
// one. Throws FileWriteError naming the file.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace gaitdds::core::io
