// Where pheromone maps keep their per-cell arrays. Hundreds of maps read at
// random every tick (each catch-up a few tiles of another agent's map) touch
// thousands of 4 KiB pages, more than the TLB holds. So the arrays come from
// one process-wide pool of 2 MiB chunks, bump-allocated, 64-byte aligned;
// once a process holds more than one chunk of them (a team of hundreds, not
// an agent process's few maps) each new chunk is advised as a transparent
// huge page, and the team's maps sit in a few TLB entries. Where the kernel
// declines (THP off, another OS) the pages are ordinary: only speed differs.
//
// A chunk goes back to the system when every block in it has been freed (the
// newest one is kept for reuse), so a process running run after run does not
// grow. Thread-safe; blocks are never moved.
#pragma once

#include <cstddef>
#include <vector>

namespace antsar {

void* map_memory_allocate(size_t bytes);
void map_memory_free(void* p, size_t bytes);

struct MapMemoryStats {
  size_t chunks = 0;       // held now
  size_t huge_advised = 0; // of them, advised as huge pages
  size_t live_blocks = 0;
};
MapMemoryStats map_memory_stats();

template <class T>
struct MapAllocator {
  using value_type = T;
  MapAllocator() = default;
  template <class U>
  constexpr MapAllocator(const MapAllocator<U>&) noexcept {}  // NOLINT: rebinding
  T* allocate(size_t n) { return static_cast<T*>(map_memory_allocate(n * sizeof(T))); }
  void deallocate(T* p, size_t n) noexcept { map_memory_free(p, n * sizeof(T)); }
  friend constexpr bool operator==(const MapAllocator&, const MapAllocator&) { return true; }
};

template <class T>
using MapVector = std::vector<T, MapAllocator<T>>;

}  // namespace antsar
