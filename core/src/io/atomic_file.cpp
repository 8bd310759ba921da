#include "gaitdds/core/io/atomic_file.hpp"

#include <fstream>

namespace gaitdds::core::io {

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    write(out);
    out.flush();
    if (!out) {
      throw FileWriteError(temporary.string() + ": cannot write");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    throw FileWriteError(path.string() + ": cannot rename " + temporary.string() + ": " + error.message());
  }
}

}  // namespace gaitdds::core::io
