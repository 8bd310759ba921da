#include "gaitdds/core/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <string>

namespace gaitdds::core::io {
namespace {

std::string errno_text() { return std::strerror(errno); }

// Writes all of `bytes` to a new `path` and fsyncs it: after this the bytes
// survive a power cut.
void write_durably(const std::filesystem::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw FileWriteError(path.string() + ": cannot write: " + errno_text());
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      const std::string reason = errno_text();
      ::close(fd);
      throw FileWriteError(path.string() + ": cannot write: " + reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string reason = errno_text();
    ::close(fd);
    throw FileWriteError(path.string() + ": cannot sync: " + reason);
  }
  ::close(fd);
}

// Makes a rename inside `folder` survive a power cut.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw FileWriteError(folder.string() + ": cannot open the folder to sync it: " + errno_text());
  }
  const int synced = ::fsync(fd);
  const std::string reason = errno_text();
  ::close(fd);
  if (synced != 0) {
    throw FileWriteError(folder.string() + ": cannot sync the folder: " + reason);
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream content;
  write(content);
  if (!content) {
    throw FileWriteError(path.string() + ": cannot write: the content could not be formatted");
  }
  const std::filesystem::path temporary = path.string() + ".partial";
  write_durably(temporary, content.str());
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    throw FileWriteError(path.string() + ": cannot rename " + temporary.string() + ": " + error.message());
  }
  sync_folder(path.parent_path());
}

}  // namespace gaitdds::core::io
