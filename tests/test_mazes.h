// Crafted mazes shared by the engine and emulation tests.
#pragma once

namespace antsar::test {

// A U-shaped corridor: S and T are two cells apart with a wall row between
// them, so with impenetrable walls a relay chain must run the whole U (~42 m)
// and the depth procedure is needed; with penetrable walls T links S directly
// (d_eff = 2 * 10^(4.4349/28) = 2.88 m).
inline constexpr const char* kUMaze =
    "#######################\n"
    "#S....................#\n"
    "#####################.#\n"
    "#T....................#\n"
    "#######################\n";

// 7 x 5, 12 open cells, S at (1,1) and T at (5,3):
//   x 0123456
//   0 #######
//   1 #S.#..#
//   2 #.....#
//   3 #.#.#T#
//   4 #######
inline constexpr const char* kSmallMaze =
    "#######\n"
    "#S.#..#\n"
    "#.....#\n"
    "#.#.#T#\n"
    "#######\n";
inline constexpr int kSmallMazeOpen = 12;

}  // namespace antsar::test
