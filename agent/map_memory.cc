#include "agent/map_memory.h"

#include <cstdint>
#include <mutex>
#include <new>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace antsar {
namespace {

constexpr size_t kChunk = size_t{2} << 20;  // one huge page
constexpr size_t kOrdinaryChunks = 1;       // chunks not advised as huge

// The pool. A block smaller than a chunk lies within one chunk, so its
// chunk is its address rounded down to kChunk; a larger one is a chunk run
// of its own, starting at its address.
class Pool {
 public:
  void* allocate(size_t bytes) {
    const size_t size = bytes == 0 ? 64 : (bytes + 63) / 64 * 64;  // never empty: apart, and inside its chunk
    std::lock_guard<std::mutex> lock(mu_);
    if (size > kChunk / 2) {
      char* p = map(size);
      ++chunks_[reinterpret_cast<uintptr_t>(p)].live;
      return p;
    }
    if (!next_ || size > left_) {
      next_ = map(kChunk);
      left_ = kChunk;
      current_ = reinterpret_cast<uintptr_t>(next_);
    }
    char* p = next_;
    next_ += size;
    left_ -= size;
    ++chunks_[base(p)].live;
    return p;
  }

  void free(void* ptr, size_t bytes) {
    if (!ptr) return;
    std::lock_guard<std::mutex> lock(mu_);
    const uintptr_t key = bytes > kChunk / 2 ? reinterpret_cast<uintptr_t>(ptr) : base(ptr);
    auto it = chunks_.find(key);
    if (it == chunks_.end() || --it->second.live > 0) return;
    if (key == current_) {  // the chunk being filled: kept, rewound
      next_ = reinterpret_cast<char*>(key);
      left_ = kChunk;
      return;
    }
    unmap(reinterpret_cast<char*>(key), it->second.size);
    huge_ -= it->second.huge;
    chunks_.erase(it);
  }

  MapMemoryStats stats() {
    std::lock_guard<std::mutex> lock(mu_);
    MapMemoryStats s;
    s.chunks = chunks_.size();
    s.huge_advised = huge_;
    for (const auto& [k, c] : chunks_) s.live_blocks += c.live;
    return s;
  }

 private:
  struct Chunk {
    size_t size = 0;
    size_t live = 0;
    bool huge = false;
  };
  static uintptr_t base(const void* p) { return reinterpret_cast<uintptr_t>(p) / kChunk * kChunk; }

  // An aligned run of whole chunks, entered in chunks_ (live 0).
  char* map(size_t bytes) {
    const size_t size = (bytes + kChunk - 1) / kChunk * kChunk;
    char* p = nullptr;
#if defined(__linux__)
    void* raw = mmap(nullptr, size + kChunk, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto at = reinterpret_cast<uintptr_t>(raw);
    const uintptr_t aligned = (at + kChunk - 1) / kChunk * kChunk;
    if (aligned > at) munmap(raw, aligned - at);
    if (at + kChunk > aligned) munmap(reinterpret_cast<void*>(aligned + size), at + kChunk - aligned);
    p = reinterpret_cast<char*>(aligned);
#else
    p = static_cast<char*>(::operator new(size, std::align_val_t{kChunk}));
#endif
    Chunk& c = chunks_[reinterpret_cast<uintptr_t>(p)];
    c.size = size;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (chunks_.size() > kOrdinaryChunks) c.huge = madvise(p, size, MADV_HUGEPAGE) == 0;  // a hint only
#endif
    huge_ += c.huge;
    return p;
  }

  static void unmap(char* p, size_t size) {
#if defined(__linux__)
    munmap(p, size);
#else
    (void)size;
    ::operator delete(p, std::align_val_t{kChunk});
#endif
  }

  std::mutex mu_;
  std::unordered_map<uintptr_t, Chunk> chunks_;  // by first address
  uintptr_t current_ = 0;                        // the chunk being filled (0: none)
  char* next_ = nullptr;                         // its bump pointer
  size_t left_ = 0;
  size_t huge_ = 0;
};

Pool& pool() {
  static Pool* p = new Pool;  // never destroyed: maps in static objects may outlive main
  return *p;
}

}  // namespace

void* map_memory_allocate(size_t bytes) { return pool().allocate(bytes); }
void map_memory_free(void* p, size_t bytes) { pool().free(p, bytes); }
MapMemoryStats map_memory_stats() { return pool().stats(); }

}  // namespace antsar
