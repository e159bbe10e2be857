#include "agent/pheromone_map.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "world/cell.h"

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

// A 32-bit `since` for 16-bit stamps: every narrow stamp is <= 65535.
uint16_t narrow_since(uint32_t since) { return static_cast<uint16_t>(std::min<uint32_t>(since, PheromoneMap::kNarrowMax)); }

// Masked maximum over one tile into a 32-bit inbox: only cells changed
// since `since` are offered. Returns how many were. S: stamps, V: values,
// B: the inbox. (The 16-bit inbox's kernel is offer_list16 below.)
template <class S, class V, class B>
inline int offer_kernel(const S* __restrict st, const V* __restrict mine, B* __restrict best, S since) {
  int k = 0;
  for (int i = 0; i < PheromoneMap::kTile; ++i) {
    const bool changed = st[i] > since;
    k += changed;
    const B v = changed ? static_cast<B>(mine[i]) : B{0};
    const B b = best[i];
    best[i] = v > b ? v : b;
  }
  return k;
}

template <class S>
inline int count_kernel(const S* __restrict st, S since) {
  int k = 0;
  for (int i = 0; i < PheromoneMap::kTile; ++i) k += st[i] > since;
  return k;
}

// Merges one tile of an inbox into a map's tile, empties the inbox tile
// and returns grown + 65536 x fresh (grown from zero) cell counts.
template <class B, class V, class S>
inline uint32_t take_kernel(B* __restrict b, V* __restrict v, S* __restrict st, S stamp) {
  // Written with "kept" (the cell does not grow), which for integers is an
  // unsigned >=: a max and a compare on AVX2, where a > is three instructions.
  S kept_count = 0, f = 0;  // at most kTile: counted in the stamps' lanes
  for (int i = 0; i < PheromoneMap::kTile; ++i) {
    const V bi = static_cast<V>(b[i]), vi = v[i];
    const S kept = !(bi > vi) ? static_cast<S>(~S{0}) : S{0};
    const S zero = vi == V{0} ? S{1} : S{0};
    kept_count = static_cast<S>(kept_count + (kept & S{1}));
    f = static_cast<S>(f + (zero & static_cast<S>(~kept)));
    v[i] = bi > vi ? bi : vi;
    st[i] = static_cast<S>((st[i] & kept) | (stamp & static_cast<S>(~kept)));
    b[i] = B{0};
  }
  const uint32_t g = PheromoneMap::kTile - static_cast<uint32_t>(kept_count);
  return g | (static_cast<uint32_t>(f) << 16);
}

ANTSAR_TILE_KERNEL int offer16_to32(const uint16_t* st, const uint16_t* mine, float* best, uint16_t since) {
  return offer_kernel(st, mine, best, since);
}
ANTSAR_TILE_KERNEL int offer32(const uint32_t* st, const float* mine, float* best, uint32_t since) {
  return offer_kernel(st, mine, best, since);
}
ANTSAR_TILE_KERNEL int count16(const uint16_t* st, uint16_t since) { return count_kernel(st, since); }
ANTSAR_TILE_KERNEL int count32(const uint32_t* st, uint32_t since) { return count_kernel(st, since); }
ANTSAR_TILE_KERNEL uint32_t take16(uint16_t* b, uint16_t* v, uint16_t* st, uint16_t stamp) {
  return take_kernel(b, v, st, stamp);
}
ANTSAR_TILE_KERNEL uint32_t take16_to32(uint16_t* b, float* v, uint32_t* st, uint32_t stamp) {
  return take_kernel(b, v, st, stamp);
}
ANTSAR_TILE_KERNEL uint32_t take32(float* b, float* v, uint32_t* st, uint32_t stamp) {
  return take_kernel(b, v, st, stamp);
}

WideningReason widening_reason(float value, uint32_t stamp) {
  if (stamp > PheromoneMap::kNarrowMax) return WideningReason::StampAbove65535;
  if (value > static_cast<float>(PheromoneMap::kNarrowMax)) return WideningReason::ValueAbove65535;
  return WideningReason::FractionalValue;
}

std::shared_ptr<const PheromoneMap::Layout> make_tile_layout(int width, int height) {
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

}  // namespace

namespace map_kernels {

// A whole narrow catch-up (16-bit map and inbox): the walk of the tiles
// changed since `since`, newest first from tile t, with the kernel inlined,
// so the loader's choice is made once a catch-up, not once a tile. The
// inbox is raised by an AND mask and the count kept in 16-bit lanes, the
// one form GCC vectorises for AVX2 and the baseline (no unsigned 16-bit
// compares there; a select of a conditionally read value is control flow
// to it): written as the float form, it ran scalar, with a branch a cell,
// on AVX2.
ANTSAR_TILE_KERNEL int offer_list16(const uint16_t* __restrict st, const uint16_t* __restrict mine,
                                    uint16_t* __restrict best, uint64_t* __restrict touched,
                                    const uint32_t* __restrict tile_stamp, const int32_t* __restrict older, int32_t t,
                                    uint32_t since) {
  // Narrow stamps are <= 65535: nothing in a narrow map is newer than that.
  if (since >= PheromoneMap::kNarrowMax) return 0;
  // "Changed" as stamp >= since + 1: an unsigned >= is a max and a compare
  // on AVX2, where a > is three instructions.
  const auto from = static_cast<uint16_t>(since + 1);
  int k = 0;
  for (; t >= 0 && tile_stamp[t] > since; t = older[t]) {
    const size_t first = static_cast<size_t>(t) * PheromoneMap::kTile;
    const uint16_t* s = st + first;
    const uint16_t* m = mine + first;
    uint16_t* b = best + first;
    uint16_t n = 0;
    for (int i = 0; i < PheromoneMap::kTile; ++i) {
      const auto changed = static_cast<uint16_t>(s[i] >= from);
      n = static_cast<uint16_t>(n + changed);
      const auto v = static_cast<uint16_t>(m[i] & static_cast<uint16_t>(-changed));
      b[i] = v > b[i] ? v : b[i];
    }
    k += n;
    touched[t / 64] |= uint64_t{1} << (t % 64);
  }
  return k;
}

}  // namespace map_kernels

std::shared_ptr<const PheromoneMap::Layout> PheromoneMap::tile_layout(int width, int height) {
  static std::mutex mu;
  static std::map<std::pair<int, int>, std::shared_ptr<const Layout>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto& l = cache[{width, height}];
  if (!l) l = make_tile_layout(width, height);
  return l;
}

std::shared_ptr<const PheromoneMap::Layout> PheromoneMap::compact_layout(int width, int height,
                                                                         std::span<const int> first) {
  auto l = std::make_shared<Layout>();
  l->width = std::max(width, 0);
  l->height = std::max(height, 0);
  const int cells = l->width * l->height;
  std::vector<uint8_t> is_first(cells, 0);
  for (int c : first)
    if (c >= 0 && c < cells) is_first[c] = 1;
  l->slot.resize(cells);
  // Each group in Morton order from the next tile boundary on.
  for (const uint8_t group : {uint8_t{1}, uint8_t{0}}) {
    std::vector<std::pair<uint32_t, int>> order;
    for (int c = 0; c < cells; ++c)
      if (is_first[c] == group) order.push_back({morton_code({c % l->width, c / l->width}), c});
    std::sort(order.begin(), order.end());
    size_t s = l->cell.size();
    l->cell.resize(s + (order.size() + kTile - 1) / kTile * kTile, -1);
    for (const auto& [code, c] : order) {
      l->slot[c] = static_cast<uint32_t>(s);
      l->cell[s++] = c;
    }
  }
  l->tiles = static_cast<int>(l->cell.size() / kTile);
  return l;
}

const char* widening_text(WideningReason r) {
  switch (r) {
    case WideningReason::None: return "";
    case WideningReason::StartedWide: return "started wide";
    case WideningReason::FractionalValue: return "fractional value";
    case WideningReason::ValueAbove65535: return "value above 65535";
    case WideningReason::StampAbove65535: return "stamp above 65535";
    case WideningReason::Evaporation: return "evaporation";
  }
  return "";
}

const char* tile_kernel_isa() {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v4 (AVX-512)";
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3 (AVX2)";
  return "x86-64 (SSE2)";
#else
  return "portable C++";
#endif
}

PheromoneMap::PheromoneMap(int cells) : PheromoneMap(cells, cells > 0 ? 1 : 0) {}

PheromoneMap::PheromoneMap(int width, int height, bool wide, std::shared_ptr<const Layout> layout)
    : layout_(layout ? std::move(layout) : tile_layout(width, height)),
      cells_(std::max(width, 0) * std::max(height, 0)), wide_(wide),
      tile_stamp_(layout_->tiles, 0), newer_(layout_->tiles, -1), older_(layout_->tiles, -1) {
  if (layout_->slot.size() != static_cast<size_t>(cells_))
    throw std::invalid_argument("pheromone map: a layout of " + std::to_string(layout_->slot.size()) +
                                " cells for a grid of " + std::to_string(cells_));
  const size_t slots = static_cast<size_t>(layout_->tiles) * kTile;
  if (wide_) {
    v32_.assign(slots, 0.0f);
    s32_.assign(slots, 0);
    widening_ = {0, WideningReason::StartedWide};
  } else {
    v16_.assign(slots, 0);
    s16_.assign(slots, 0);
  }
}

void PheromoneMap::raise(uint32_t tile, uint32_t stamp) {
  const auto t = static_cast<int32_t>(tile);
  if (t == newest_) {  // the common case: already at the front
    tile_stamp_[t] = stamp;
    return;
  }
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

void PheromoneMap::widen(uint32_t stamp, WideningReason reason) {
  if (wide_) return;
  v32_.assign(v16_.begin(), v16_.end());
  s32_.assign(s16_.begin(), s16_.end());
  MapVector<uint16_t>().swap(v16_);
  MapVector<uint16_t>().swap(s16_);
  wide_ = true;
  widening_ = {stamp, reason};
}

bool PheromoneMap::merge_widened(uint32_t slot, float value, uint32_t stamp) {
  widen(stamp, widening_reason(value, stamp));
  if (v32_[slot] == 0.0f) ++known_version_;
  v32_[slot] = value;
  touch(slot, stamp);
  return true;
}

std::vector<float> PheromoneMap::values() const {
  std::vector<float> out(cells_);
  for (int c = 0; c < cells_; ++c) out[c] = value(c);
  return out;
}

void PheromoneMap::deposit_slot(uint32_t s, float tau, uint32_t stamp) {
  if (!wide_) {
    const float was = static_cast<float>(v16_[s]);
    const float now = was + tau;
    if (narrow_holds(now, stamp)) {
      v16_[s] = static_cast<uint16_t>(now);
      if ((was > 0.0f) != (now > 0.0f)) ++known_version_;
      touch(s, stamp);
      return;
    }
    widen(stamp, widening_reason(now, stamp));
  }
  const bool was_known = v32_[s] > 0.0f;
  v32_[s] += tau;
  if (was_known != (v32_[s] > 0.0f)) ++known_version_;
  touch(s, stamp);
}

void PheromoneMap::merge(std::span<const PheromoneEntry> entries, uint32_t stamp) {
  for (const auto& e : entries) merge(static_cast<int>(e.cell), e.value, stamp);
}

void PheromoneMap::scale(float factor, uint32_t stamp) {
  if (factor == 1.0f) return;  // x 1 changes nothing
  widen(std::max(stamp, newest_ >= 0 ? tile_stamp_[newest_] : 0), WideningReason::Evaporation);
  for (float& v : v32_) {
    const bool was_known = v > 0.0f;
    v *= factor;
    if (was_known && !(v > 0.0f)) ++known_version_;  // evaporated to nothing
  }
}

namespace {
// Appends every slot of first .. last - 1 stamped after `since`.
template <class Stamp, class Value>
void append_since(const Stamp* stamps, const Value* values, const int32_t* cell, size_t first, size_t last,
                  uint32_t since, std::vector<PheromoneEntry>& out) {
  for (size_t s = first; s < last; ++s)
    if (stamps[s] > since) out.push_back({static_cast<uint32_t>(cell[s]), static_cast<float>(values[s])});
}
}  // namespace

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const {
  const int32_t* cell = layout_->cell.data();
  thread_local std::vector<size_t> tiles;  // reused: an agent process asks this for every newcomer
  tiles.clear();
  for_each_tile_since(since, [&](size_t t) { tiles.push_back(t); });
  std::sort(tiles.begin(), tiles.end());  // the payload lists cells in tile order
  for (size_t t : tiles) {
    if (wide_) append_since(s32_.data(), v32_.data(), cell, t * kTile, (t + 1) * kTile, since, out);
    else append_since(s16_.data(), v16_.data(), cell, t * kTile, (t + 1) * kTile, since, out);
  }
}

int PheromoneMap::count_since(uint32_t since) const {
  int n = 0;
  for_each_tile_since(since, [&](size_t t) {
    n += wide_ ? count32(s32_.data() + t * kTile, since) : count16(s16_.data() + t * kTile, narrow_since(since));
  });
  return n;
}

int PheromoneMap::offer_since_slow(uint32_t since, PheromoneInbox& inbox) const {
  int changed = 0;
  if (inbox.layout_ != layout_) {  // another grid: cell by cell
    for_each_tile_since(since, [&](size_t t) {
      for (size_t s = t * kTile; s < (t + 1) * kTile; ++s) {
        if (slot_stamp(s) > since) {
          ++changed;
          inbox.offer(layout_->cell[s], slot_value(s));
        }
      }
    });
    return changed;
  }
  if (wide_ && !inbox.wide_) inbox.widen();
  const uint16_t since16 = narrow_since(since);
  for_each_tile_since(since, [&](size_t t) {
    const size_t first = t * kTile;
    if (wide_)
      changed += offer32(s32_.data() + first, v32_.data() + first, inbox.b32_.data() + first, since);
    else
      changed += offer16_to32(s16_.data() + first, v16_.data() + first, inbox.b32_.data() + first, since16);
    inbox.mark(t);
  });
  return changed;
}

int PheromoneMap::take(PheromoneInbox& inbox, uint32_t stamp) {
  if (inbox.layout_ != layout_) return 0;
  if (!wide_ && stamp > kNarrowMax && !inbox.empty()) widen(stamp, WideningReason::StampAbove65535);
  int grown = 0;
  // A narrow map offered values it may not hold: cell by cell, each merge
  // widening the map if it must.
  const bool one_by_one = !wide_ && inbox.wide_;
  for (size_t w = 0; w < inbox.touched_.size(); ++w) {
    uint64_t bits = inbox.touched_[w];
    inbox.touched_[w] = 0;
    while (bits) {
      const size_t t = w * 64 + static_cast<size_t>(__builtin_ctzll(bits));
      bits &= bits - 1;
      const size_t first = t * kTile;
      if (one_by_one) {
        for (size_t s = first; s < first + kTile; ++s) {
          const float b = inbox.b32_[s];
          if (b > 0.0f) grown += merge_slot(static_cast<uint32_t>(s), b, stamp);
          inbox.b32_[s] = 0.0f;
        }
        continue;
      }
      uint32_t gf;
      if (!wide_)
        gf = take16(inbox.b16_.data() + first, v16_.data() + first, s16_.data() + first, static_cast<uint16_t>(stamp));
      else if (inbox.wide_)
        gf = take32(inbox.b32_.data() + first, v32_.data() + first, s32_.data() + first, stamp);
      else
        gf = take16_to32(inbox.b16_.data() + first, v32_.data() + first, s32_.data() + first, stamp);
      if (const uint32_t g = gf & 0xffff) {
        grown += static_cast<int>(g);
        if (stamp > tile_stamp_[t]) raise(static_cast<uint32_t>(t), stamp);
        if (gf >> 16) ++known_version_;
      }
    }
  }
  // Single offers (deposits heard); those in a touched tile are done.
  for (uint32_t s : inbox.sparse_) {
    const float b = inbox.best(s);
    if (b > 0.0f) grown += merge_slot(static_cast<uint32_t>(s), b, stamp);
    if (inbox.wide_) inbox.b32_[s] = 0.0f; else inbox.b16_[s] = 0;
  }
  inbox.sparse_.clear();
  // An inbox widened by one tick's offers goes back to its map's width.
  if (inbox.wide_ && !wide_) {
    MapVector<float>().swap(inbox.b32_);
    inbox.b16_.assign(v16_.size(), 0);
    inbox.wide_ = false;
  }
  return grown;
}

PheromoneInbox::PheromoneInbox(const PheromoneMap& like)
    : layout_(like.layout_), cells_(like.cells_), wide_(like.wide_),
      touched_((like.tile_stamp_.size() + 63) / 64, 0) {
  const size_t slots = static_cast<size_t>(layout_->tiles) * PheromoneMap::kTile;
  if (wide_) b32_.assign(slots, 0.0f); else b16_.assign(slots, 0);
}

void PheromoneInbox::widen() {
  if (wide_) return;
  b32_.assign(b16_.begin(), b16_.end());
  MapVector<uint16_t>().swap(b16_);
  wide_ = true;
}

bool PheromoneInbox::empty() const {
  for (uint64_t w : touched_)
    if (w) return false;
  return sparse_.empty();
}

int PheromoneMap::known_count() const {
  if (wide_) return static_cast<int>(std::count_if(v32_.begin(), v32_.end(), [](float v) { return v > 0.0f; }));
  return static_cast<int>(std::count_if(v16_.begin(), v16_.end(), [](uint16_t v) { return v > 0; }));
}

}  // namespace antsar
