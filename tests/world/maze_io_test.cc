#include "world/maze_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "world/generator.h"
#include "world/presets.h"

namespace antsar {
namespace {

const char* kGood =
    "#######\n"
    "#S....#\n"
    "#.###.#\n"
    "#....T#\n"
    "#######\n";

std::string error_of(const std::string& text) {
  try {
    parse_maze(text, "m.txt");
  } catch (const MazeError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MazeIo, ParsesGoodMaze) {
  const Grid g = parse_maze(kGood, "m.txt");
  EXPECT_EQ(g.width(), 7);
  EXPECT_EQ(g.height(), 5);
  EXPECT_EQ(g.base(), (Cell{1, 1}));
  EXPECT_EQ(g.target(), (Cell{5, 3}));
  EXPECT_TRUE(g.open({1, 1}));
  EXPECT_TRUE(g.open({5, 3}));
  EXPECT_TRUE(g.open({1, 2}));
  EXPECT_FALSE(g.open({2, 2}));
  EXPECT_EQ(g.open_count(), 5 + 2 + 5);
  EXPECT_EQ(g.validate(), "");
  EXPECT_EQ(format_maze(g), kGood);
}

TEST(MazeIo, ToleratesMissingTrailingNewlineAndCrlf) {
  std::string no_nl(kGood);
  no_nl.pop_back();
  EXPECT_EQ(format_maze(parse_maze(no_nl, "a")), kGood);
  std::string crlf;
  for (char c : std::string(kGood)) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(format_maze(parse_maze(crlf, "a")), kGood);
  crlf.resize(crlf.size() - 2);  // no final CRLF
  EXPECT_EQ(format_maze(parse_maze(crlf, "a")), kGood);
}

TEST(MazeIo, BaseAndTargetAnywhereOpen) {
  const Grid g = parse_maze(
      "#######\n"
      "#.T...#\n"
      "#.###.#\n"
      "#...S.#\n"
      "#######\n",
      "m.txt");
  EXPECT_EQ(g.base(), (Cell{4, 3}));
  EXPECT_EQ(g.target(), (Cell{2, 1}));
}

TEST(MazeIoErrors, RaggedShortRow) {
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.\n#....T#\n#######\n"),
            "m.txt:3:7: ragged row: 6 columns, expected 7");
}

TEST(MazeIoErrors, RaggedLongRow) {
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.#\n#....T##\n#######\n"),
            "m.txt:4:8: ragged row: 8 columns, expected 7");
}

TEST(MazeIoErrors, BlankLineInside) {
  EXPECT_EQ(error_of("#######\n#S....#\n\n#.###.#\n#....T#\n#######\n"),
            "m.txt:3:1: ragged row: 0 columns, expected 7");
  // Two trailing newlines: the second makes an empty sixth row.
  EXPECT_EQ(error_of(std::string(kGood) + "\n"), "m.txt:6:1: ragged row: 0 columns, expected 7");
}

TEST(MazeIoErrors, UnknownCharacter) {
  EXPECT_EQ(error_of("#######\n#S....#\n#.x##.#\n#....T#\n#######\n"),
            "m.txt:3:3: unknown character 'x' (expected '#', '.', 'S' or 'T')");
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.#\n#...\tT#\n#######\n"),
            "m.txt:4:5: unknown character 0x09 (expected '#', '.', 'S' or 'T')");
  // A lowercase s is not a base.
  EXPECT_EQ(error_of("#######\n#s....#\n#.###.#\n#....T#\n#######\n"),
            "m.txt:2:2: unknown character 's' (expected '#', '.', 'S' or 'T')");
}

TEST(MazeIoErrors, MissingBaseOrTarget) {
  EXPECT_EQ(error_of("#######\n#.....#\n#.###.#\n#....T#\n#######\n"), "m.txt: missing base 'S'");
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.#\n#.....#\n#######\n"), "m.txt: missing target 'T'");
}

TEST(MazeIoErrors, RepeatedBaseOrTarget) {
  EXPECT_EQ(error_of("#######\n#S....#\n#S###.#\n#....T#\n#######\n"),
            "m.txt:3:2: repeated base 'S' (first at 2:2)");
  EXPECT_EQ(error_of("#######\n#S..T.#\n#.###.#\n#....T#\n#######\n"),
            "m.txt:4:6: repeated target 'T' (first at 2:5)");
}

TEST(MazeIoErrors, OpenBorder) {
  EXPECT_EQ(error_of("###.###\n#S....#\n#.###.#\n#....T#\n#######\n"), "m.txt:1:4: open cell on the border");
  EXPECT_EQ(error_of("#######\n#S....#\n..###.#\n#....T#\n#######\n"), "m.txt:3:1: open cell on the border");
  EXPECT_EQ(error_of("#######\n#S....#\n#.###..\n#....T#\n#######\n"), "m.txt:3:7: open cell on the border");
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.#\n#....T#\n#####.#\n"), "m.txt:5:6: open cell on the border");
  // S and T are open cells too.
  EXPECT_EQ(error_of("#######\nS.....#\n#.###.#\n#....T#\n#######\n"), "m.txt:2:1: open cell on the border");
  EXPECT_EQ(error_of("#######\n#S....#\n#.###.#\n#.....#\n#####T#\n"), "m.txt:5:6: open cell on the border");
}

TEST(MazeIoErrors, NotConnected) {
  EXPECT_EQ(error_of("#######\n#S....#\n#.#####\n#...#T#\n#######\n"),
            "m.txt:4:6: target 'T' is not connected to base 'S' at 2:2");
}

TEST(MazeIoErrors, TooSmall) {
  EXPECT_EQ(error_of("####\n#ST#\n#..#\n#..#\n####\n"), "m.txt: maze is 4x5, smaller than 5x5");
  EXPECT_EQ(error_of("#####\n#S.T#\n#####\n#####\n"), "m.txt: maze is 5x4, smaller than 5x5");
  EXPECT_EQ(error_of(""), "m.txt: empty maze");
  EXPECT_EQ(error_of("\n"), "m.txt: maze is 0x1, smaller than 5x5");
  // 5x5 is the smallest accepted size.
  EXPECT_NO_THROW(parse_maze("#####\n#S..#\n#...#\n#..T#\n#####\n", "m.txt"));
}

TEST(MazeIoErrors, TooLarge) {
  const std::string wide(4098, '#');
  EXPECT_EQ(error_of(wide + "\n" + wide + "\n"), "m.txt:1:4098: more than 4097 columns");
  std::string tall;
  for (int i = 0; i < 4098; ++i) tall += "#####\n";
  EXPECT_EQ(error_of(tall), "m.txt:4098: more than 4097 rows");
}

TEST(MazeIoErrors, MessagesAreOneLine) {
  for (const char* bad : {"", "#x", "###\n##\n", "#######\n#S....#\n#.#####\n#...#T#\n#######\n"}) {
    const std::string msg = error_of(bad);
    EXPECT_NE(msg, "(no error)");
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("m.txt:", 0), 0u) << msg;
  }
}

TEST(MazeIo, LoadMissingFile) {
  try {
    load_maze("/nonexistent/dir/maze.txt");
    FAIL() << "no error";
  } catch (const MazeError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/maze.txt: cannot open file");
  }
}

TEST(MazeIo, SaveLoadRoundTrip) {
  const auto dir = std::filesystem::temp_directory_path();
  for (const Preset& preset : presets()) {
    const Grid g = make_preset(preset, 3, 0.25);
    const std::string path = (dir / ("antsar_maze_io_test_" + std::string(preset.name) + ".txt")).string();
    save_maze(g, path);
    const Grid h = load_maze(path);
    std::remove(path.c_str());
    ASSERT_EQ(h.width(), g.width());
    ASSERT_EQ(h.height(), g.height());
    EXPECT_TRUE((h.cells() == g.cells()).all());
    EXPECT_EQ(h.base(), g.base());
    EXPECT_EQ(h.target(), g.target());
  }
}

TEST(MazeIo, RoundTripKeepsMovedBaseAndTarget) {
  GeneratorParams gp;
  gp.width = 15;
  gp.height = 11;
  Grid g = generate_maze(gp);
  g.set_base({7, 5});
  g.set_target({1, 9});
  const Grid h = parse_maze(format_maze(g), "x");
  EXPECT_EQ(h.base(), (Cell{7, 5}));
  EXPECT_EQ(h.target(), (Cell{1, 9}));
  EXPECT_EQ(format_maze(h), format_maze(g));
}

TEST(MazeIo, LoadErrorsNameThePath) {
  const auto path = (std::filesystem::temp_directory_path() / "antsar_maze_io_bad.txt").string();
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("#######\r\n#S....#\r\n#.#?#.#\r\n#....T#\r\n#######\r\n", f);
    std::fclose(f);
  }
  try {
    load_maze(path);
    FAIL() << "no error";
  } catch (const MazeError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3:4: unknown character '?' (expected '#', '.', 'S' or 'T')");
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace antsar
