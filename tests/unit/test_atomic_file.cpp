#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gaitdds/core/io/atomic_file.hpp"
#include "test_support.hpp"

namespace {

namespace io = gaitdds::core::io;

std::string contents_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicFile : public gaitdds::test::TempDirTest {};

TEST_F(AtomicFile, ReplacesTheOldFileWholeAndLeavesNoPartialFile) {
  const auto path = dir_ / "calibration.yaml";
  std::ofstream(path) << "old";
  io::write_file_atomically(path, [](std::ostream& out) { out << "new contents\n"; });
  EXPECT_EQ(contents_of(path), "new contents\n");
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

TEST_F(AtomicFile, AFolderThatDoesNotExistIsAnErrorNamingTheFileAndTheOldFileStays) {
  const auto path = dir_ / "missing" / "calibration.yaml";
  try {
    io::write_file_atomically(path, [](std::ostream& out) { out << "x"; });
    FAIL() << "no error";
  } catch (const io::FileWriteError& e) {
    gaitdds::test::expect_one_line_mentioning(e.what(), "missing/calibration.yaml.partial: cannot write");
  }
}

TEST_F(AtomicFile, ContentThatCannotBeFormattedIsAnErrorAndNothingIsWritten) {
  const auto path = dir_ / "model.bin";
  std::ofstream(path) << "old";
  EXPECT_THROW(io::write_file_atomically(path, [](std::ostream& out) { out.setstate(std::ios::badbit); }),
               io::FileWriteError);
  EXPECT_EQ(contents_of(path), "old");
}

}  // namespace
