// The maps' memory pool (agent/map_memory.h): blocks apart and aligned, every
// chunk given back once its blocks are freed (a process running run after
// run does not grow), and chunks past the first advised as huge pages.
#include "agent/map_memory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "agent/pheromone_map.h"

namespace antsar {
namespace {

TEST(MapMemory, BlocksAreAlignedApartAndWritable) {
  const MapMemoryStats before = map_memory_stats();
  std::vector<std::pair<char*, size_t>> blocks;
  for (size_t bytes : {1u, 63u, 64u, 0u, 65u, 5000u, 128u, 0u, 3u})
    blocks.push_back({static_cast<char*>(map_memory_allocate(bytes)), bytes});
  for (size_t k = 0; k < blocks.size(); ++k) {
    EXPECT_EQ(reinterpret_cast<uintptr_t>(blocks[k].first) % 64, 0u) << "block " << k;
    std::memset(blocks[k].first, static_cast<int>(k + 1), blocks[k].second);
  }
  for (size_t k = 0; k + 1 < blocks.size(); ++k)  // even an empty one is a block of its own
    for (size_t m = k + 1; m < blocks.size(); ++m) EXPECT_NE(blocks[k].first, blocks[m].first);
  for (size_t k = 0; k < blocks.size(); ++k)  // no block overwrote another
    for (size_t b = 0; b < blocks[k].second; ++b) ASSERT_EQ(blocks[k].first[b], static_cast<char>(k + 1));
  EXPECT_EQ(map_memory_stats().live_blocks, before.live_blocks + blocks.size());
  for (const auto& [p, bytes] : blocks) map_memory_free(p, bytes);
  EXPECT_EQ(map_memory_stats().live_blocks, before.live_blocks);
}

TEST(MapMemory, ChunksGoBackWhenTheirBlocksAreFreed) {
  const MapMemoryStats before = map_memory_stats();
  std::vector<void*> blocks;
  for (int k = 0; k < 5000; ++k) blocks.push_back(map_memory_allocate(4096));  // 20 MB: ten chunks
  void* large = map_memory_allocate(size_t{5} << 20);                         // a run of chunks of its own
  EXPECT_GE(map_memory_stats().chunks, before.chunks + 10);
  for (void* p : blocks) map_memory_free(p, 4096);
  map_memory_free(large, size_t{5} << 20);
  const MapMemoryStats after = map_memory_stats();
  EXPECT_EQ(after.live_blocks, before.live_blocks);
  EXPECT_LE(after.chunks, before.chunks + 1);  // at most the newest, kept for reuse
}

TEST(MapMemory, ATeamsMapsLeaveNothingBehind) {
  const MapMemoryStats before = map_memory_stats();
  {
    std::vector<PheromoneMap> team;
    for (int i = 0; i < 300; ++i) {
      team.emplace_back(64, 64);
      team.back().deposit(i % 4096, 1.0f, 1);
    }
    std::vector<PheromoneInbox> inboxes;
    for (const auto& m : team) inboxes.emplace_back(m);
    team[7].scale(0.5f, 2);  // widened: its narrow arrays go back to the pool
    EXPECT_GT(map_memory_stats().live_blocks, before.live_blocks);
  }
  const MapMemoryStats after = map_memory_stats();
  EXPECT_EQ(after.live_blocks, before.live_blocks);
  EXPECT_LE(after.chunks, before.chunks + 1);
}

TEST(MapMemory, ChunksPastTheFirstAreAdvisedAsHugePages) {
#if defined(__linux__)
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) GTEST_SKIP() << "no THP in this kernel";
  std::vector<void*> blocks;
  for (int k = 0; k < 2000; ++k) blocks.push_back(map_memory_allocate(4096));  // 8 MB
  EXPECT_GE(map_memory_stats().huge_advised, 2u);
  for (void* p : blocks) map_memory_free(p, 4096);
#else
  GTEST_SKIP() << "huge pages are asked for on Linux only";
#endif
}

}  // namespace
}  // namespace antsar
