#include "world/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "world/maze_io.h"

namespace antsar {
namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("antsar_text_file_test_" + name)).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(TextFile, ReadsAFileUpToItsCap) {
  const std::string path = temp_file("ten", "0123456789");
  const TextFile at_cap = read_text_file(path, 10);
  EXPECT_EQ(at_cap.error, "");
  EXPECT_EQ(at_cap.text, "0123456789");
  const TextFile over = read_text_file(path, 9);
  EXPECT_EQ(over.error, path + ": larger than 9 bytes, the limit for this file");
  EXPECT_EQ(over.text, "");
  std::filesystem::remove(path);
}

TEST(TextFile, AnEndlessDeviceStopsAtTheCap) {
  const TextFile f = read_text_file("/dev/zero", 1 << 20);
  EXPECT_EQ(f.error, "/dev/zero: larger than 1048576 bytes, the limit for this file");
}

TEST(TextFile, AMissingFileSaysSo) {
  EXPECT_EQ(read_text_file("/nonexistent/antsar.txt", 100).error, "/nonexistent/antsar.txt: cannot open file");
}

TEST(TextFile, AMazeFileIsCappedAtTheLargestGrid) {
  try {
    load_maze("/dev/zero");
    FAIL() << "no error";
  } catch (const MazeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: larger than " + std::to_string(kMaxMazeFileBytes) + " bytes, the limit for this file");
  }
}

}  // namespace
}  // namespace antsar
