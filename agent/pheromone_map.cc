#include "agent/pheromone_map.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <utility>

namespace antsar {
namespace {

// The tile kernels are plain loops the compiler vectorises; on x86-64 each
// is built for AVX-512, AVX2 and the baseline, and the loader picks the
// widest the CPU has (GCC function multiversioning: no -march=native).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ANTSAR_TILE_KERNEL __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define ANTSAR_TILE_KERNEL
#endif

// Masked maximum over one tile: only cells changed since `since` are
// offered. Returns how many were.
ANTSAR_TILE_KERNEL
int offer_tile(const uint32_t* __restrict st, const float* __restrict mine, float* __restrict best,
               uint32_t since) {
  int k = 0;
  for (int i = 0; i < PheromoneMap::kTile; ++i) {
    const bool changed = st[i] > since;
    k += changed;
    const float v = changed ? mine[i] : 0.0f;
    const float b = best[i];
    best[i] = v > b ? v : b;
  }
  return k;
}

ANTSAR_TILE_KERNEL
int count_tile(const uint32_t* __restrict st, uint32_t since) {
  int k = 0;
  for (int i = 0; i < PheromoneMap::kTile; ++i) k += st[i] > since;
  return k;
}

// Merges one tile of an inbox into a map's tile; returns grown and fresh
// (grown from zero) cell counts. Empties the inbox tile.
ANTSAR_TILE_KERNEL
void take_tile(float* __restrict b, float* __restrict v, uint32_t* __restrict st, uint32_t stamp, int& grown,
               int& fresh) {
  uint32_t g = 0, f = 0;
  for (int i = 0; i < PheromoneMap::kTile; ++i) {
    const float bi = b[i], vi = v[i];
    const uint32_t grows = bi > vi ? ~0u : 0u;
    const uint32_t zero = vi == 0.0f ? 1u : 0u;
    g += grows & 1u;
    f += grows & zero;
    v[i] = bi > vi ? bi : vi;
    st[i] = (st[i] & ~grows) | (stamp & grows);
    b[i] = 0.0f;
  }
  grown = static_cast<int>(g);
  fresh = static_cast<int>(f);
}

std::shared_ptr<const PheromoneMap::Layout> make_layout(int width, int height) {
  auto l = std::make_shared<PheromoneMap::Layout>();
  l->width = std::max(width, 0);
  l->height = std::max(height, 0);
  const int tx = (l->width + 7) / 8, ty = (l->height + 7) / 8;
  l->tiles = tx * ty;
  l->slot.resize(static_cast<size_t>(l->width) * l->height);
  l->cell.assign(static_cast<size_t>(l->tiles) * PheromoneMap::kTile, -1);
  for (int y = 0; y < l->height; ++y)
    for (int x = 0; x < l->width; ++x) {
      const uint32_t s = static_cast<uint32_t>(((y / 8) * tx + x / 8) * PheromoneMap::kTile + (y % 8) * 8 + x % 8);
      const int c = y * l->width + x;
      l->slot[c] = s;
      l->cell[s] = c;
    }
  return l;
}

// One layout per grid size, shared by the whole team.
std::shared_ptr<const PheromoneMap::Layout> layout_for(int width, int height) {
  static std::mutex mu;
  static std::map<std::pair<int, int>, std::shared_ptr<const PheromoneMap::Layout>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto& l = cache[{width, height}];
  if (!l) l = make_layout(width, height);
  return l;
}

}  // namespace

PheromoneMap::PheromoneMap(int cells) : PheromoneMap(cells, cells > 0 ? 1 : 0) {}

PheromoneMap::PheromoneMap(int width, int height)
    : layout_(layout_for(width, height)), cells_(std::max(width, 0) * std::max(height, 0)),
      values_(static_cast<size_t>(layout_->tiles) * kTile, 0.0f),
      stamps_(static_cast<size_t>(layout_->tiles) * kTile, 0), tile_stamp_(layout_->tiles, 0),
      newer_(layout_->tiles, -1), older_(layout_->tiles, -1) {}

void PheromoneMap::raise(uint32_t tile, uint32_t stamp) {
  const auto t = static_cast<int32_t>(tile);
  const bool listed = tile_stamp_[t] > 0;
  tile_stamp_[t] = stamp;
  if (listed) {  // unlink
    if (newer_[t] >= 0) older_[newer_[t]] = older_[t]; else newest_ = older_[t];
    if (older_[t] >= 0) newer_[older_[t]] = newer_[t];
  }
  // Its place: in front of the first tile not newer than it (the head, unless
  // a caller broke the "stamps never decrease" contract).
  int32_t before = -1, at = newest_;
  while (at >= 0 && tile_stamp_[at] > stamp) {
    before = at;
    at = older_[at];
  }
  newer_[t] = before;
  older_[t] = at;
  if (before >= 0) older_[before] = t; else newest_ = t;
  if (at >= 0) newer_[at] = t;
}

std::vector<float> PheromoneMap::values() const {
  std::vector<float> out(cells_);
  for (int c = 0; c < cells_; ++c) out[c] = values_[layout_->slot[c]];
  return out;
}

void PheromoneMap::deposit(int cell, float tau, uint32_t stamp) {
  const uint32_t s = layout_->slot[cell];
  const bool was_known = values_[s] > 0.0f;
  values_[s] += tau;
  if (was_known != (values_[s] > 0.0f)) ++known_version_;
  touch(s, stamp);
}

void PheromoneMap::merge(std::span<const PheromoneEntry> entries, uint32_t stamp) {
  for (const auto& e : entries) merge(static_cast<int>(e.cell), e.value, stamp);
}

void PheromoneMap::scale(float factor) {
  for (float& v : values_) {
    const bool was_known = v > 0.0f;
    v *= factor;
    if (was_known && !(v > 0.0f)) ++known_version_;  // evaporated to nothing
  }
}

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const {
  const int32_t* cell = layout_->cell.data();
  std::vector<size_t> tiles;
  for_each_tile_since(since, [&](size_t t) { tiles.push_back(t); });
  std::sort(tiles.begin(), tiles.end());  // the payload lists cells in tile order
  for (size_t t : tiles) {
    for (size_t s = t * kTile; s < (t + 1) * kTile; ++s)
      if (stamps_[s] > since) out.push_back({static_cast<uint32_t>(cell[s]), values_[s]});
  }
}

int PheromoneMap::count_since(uint32_t since) const {
  int n = 0;
  for_each_tile_since(since, [&](size_t t) { n += count_tile(stamps_.data() + t * kTile, since); });
  return n;
}

int PheromoneMap::offer_since(uint32_t since, PheromoneInbox& inbox) const {
  int changed = 0;
  float* best = inbox.best_.data();
  const bool same = inbox.layout_ == layout_;
  for_each_tile_since(since, [&](size_t t) {
    const size_t first = t * kTile;
    const uint32_t* st = stamps_.data() + first;
    const float* mine = values_.data() + first;
    if (!same) {  // another grid: cell by cell
      changed += count_tile(st, since);
      for (int i = 0; i < kTile; ++i)
        if (st[i] > since) inbox.offer(layout_->cell[first + i], mine[i]);
      return;
    }
    changed += offer_tile(st, mine, best + first, since);
    inbox.mark(t);
  });
  return changed;
}

int PheromoneMap::take(PheromoneInbox& inbox, uint32_t stamp) {
  int grown = 0;
  if (inbox.layout_ != layout_) return 0;
  for (size_t w = 0; w < inbox.touched_.size(); ++w) {
    uint64_t bits = inbox.touched_[w];
    inbox.touched_[w] = 0;
    while (bits) {
      const size_t t = w * 64 + static_cast<size_t>(__builtin_ctzll(bits));
      bits &= bits - 1;
      const size_t first = t * kTile;
      int g = 0, fresh = 0;
      take_tile(inbox.best_.data() + first, values_.data() + first, stamps_.data() + first, stamp, g, fresh);
      if (g) {
        grown += g;
        if (stamp > tile_stamp_[t]) raise(static_cast<uint32_t>(t), stamp);
        if (fresh) ++known_version_;
      }
    }
  }
  // Single offers (deposits heard); those in a touched tile are done.
  for (uint32_t s : inbox.sparse_) {
    float& b = inbox.best_[s];
    if (b > values_[s]) {
      if (values_[s] == 0.0f) ++known_version_;
      values_[s] = b;
      touch(s, stamp);
      ++grown;
    }
    b = 0.0f;
  }
  inbox.sparse_.clear();
  return grown;
}

PheromoneInbox::PheromoneInbox(const PheromoneMap& like)
    : layout_(like.layout_), cells_(like.cells_), best_(like.values_.size(), 0.0f),
      touched_((like.tile_stamp_.size() + 63) / 64, 0) {}

bool PheromoneInbox::empty() const {
  for (uint64_t w : touched_)
    if (w) return false;
  return sparse_.empty();
}

int PheromoneMap::known_count() const {
  return static_cast<int>(std::count_if(values_.begin(), values_.end(), [](float v) { return v > 0.0f; }));
}

}  // namespace antsar
