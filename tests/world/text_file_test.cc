#include "world/text_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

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

namespace fs = std::filesystem;

// Names of the files in dir whose name starts with prefix.
std::vector<std::string> files_starting(const fs::path& dir, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().filename().string());
  return out;
}

TEST(TextFile, AWrittenFileHoldsTheNewTextWholeAndNoTemporaryIsLeft) {
  const fs::path dir = fs::temp_directory_path() / ("antsar_text_file_write_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "result.json").string();
  write_text_file(path, "a much longer first text\n");
  write_text_file(path, "short\n");
  EXPECT_EQ(read_text_file(path, 100).text, "short\n") << "none of the longer old text is left";
  EXPECT_EQ(files_starting(dir, ""), std::vector<std::string>{"result.json"});
  fs::remove_all(dir);
}

TEST(TextFile, AFileThatCannotBeWrittenIsNamedWithTheReason) {
  try {
    write_text_file("/nonexistent/antsar/result.json", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/antsar/result.json: cannot write (No such file or directory)");
  }
}

// A device or a symlink is written through, never replaced by a file.
TEST(TextFile, ADeviceOrASymlinkIsWrittenInPlace) {
  write_text_file("/dev/null", "nothing\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(files_starting("/dev", "null.tmp").empty());
  const fs::path dir = fs::temp_directory_path() / ("antsar_text_file_link_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::create_symlink(dir / "target.txt", dir / "link.txt");
  write_text_file((dir / "link.txt").string(), "through\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read_text_file((dir / "target.txt").string(), 100).text, "through\n");
  fs::remove_all(dir);
}

// A private key is its owner's alone from the moment it exists, and stays
// so when it replaces a readable file.
TEST(TextFile, AnOwnerOnlyFileIsReadableByItsOwnerAlone) {
  const fs::path dir = fs::temp_directory_path() / ("antsar_text_file_mode_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const mode_t old = ::umask(0);
  const std::string open_file = (dir / "open.txt").string(), key = (dir / "key.pem").string();
  write_text_file(open_file, "anyone\n");
  write_text_file(key, "readable first\n");
  write_text_file(key, "secret\n", FileAccess::OwnerOnly);
  ::umask(old);
  EXPECT_EQ(fs::status(open_file).permissions(), fs::perms(0666));
  EXPECT_EQ(fs::status(key).permissions(), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(read_text_file(key, 100).text, "secret\n");
  fs::remove_all(dir);
}

// A script that reads a result while it is rewritten sees one text or the
// other, never a part of one.
TEST(TextFile, AReaderSeesTheOldTextOrTheNewNeverAPart) {
  const fs::path dir = fs::temp_directory_path() / ("antsar_text_file_race_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "result.json").string();
  const std::string a(1 << 20, 'a'), b(1 << 19, 'b');
  write_text_file(path, a);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 0; i < 200; ++i) write_text_file(path, i % 2 ? a : b);
    done = true;
  });
  int reads = 0, parts = 0;
  while (!done) {
    const TextFile f = read_text_file(path, 2 << 20);
    ++reads;
    if (f.text != a && f.text != b) ++parts;
  }
  writer.join();
  EXPECT_EQ(parts, 0) << "of " << reads << " reads";
  EXPECT_GT(reads, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace antsar
