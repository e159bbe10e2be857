// An agent's pheromone map: one value per grid cell, merged with peers by
// cell-wise maximum. There is no change log: every cell carries the stamp of
// its latest change, and cells are stored in tiles of 64 that carry the
// newest stamp of their cells, so "every cell changed since stamp s" (a
// catch-up) visits only the tiles changed since s, reading two small
// contiguous arrays; the changed tiles are found on a list ordered by
// stamp, so the tiles not sent are not even looked at. The cost of a
// catch-up does not grow with the map's history or size.
//
// The placement of cells in tiles is the map's Layout: plain 8 x 8 tiles, or
// a compact one given by whoever knows which cells will be used.
//
// Storage width: a map starts narrow, values and stamps in 16 bits, which
// holds exactly what SPEC's defaults produce (values are whole numbers of
// deposits, tau = 1, no evaporation) for the first 65,534 ticks (stamps are
// at most tick + 1). The first change the narrow form cannot hold exactly (a
// fractional or larger value, a stamp above 65,535, evaporation) widens the
// map to 32-bit floats and stamps, for good, before the change is made; the
// values seen through this interface are the same either way.
//
// Invariants: values are >= 0 and only open cells the agent has heard of are
// non-zero; merge is idempotent, commutative and associative; a tile's stamp
// is the largest stamp of its cells; stamps never decrease; the recency list
// holds exactly the tiles with a stamp > 0, by non-increasing stamp; a
// narrow map holds only whole values and stamps <= 65,535.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "agent/map_memory.h"

namespace antsar {

struct PheromoneEntry {
  uint32_t cell;  // grid index
  float value;
  friend bool operator==(const PheromoneEntry&, const PheromoneEntry&) = default;
};

// Whether an entry may be merged into a map of `cells` cells: a cell of the
// map and a finite value >= 0. The one check of every entry received, in
// the controller and in the emulation's sample checks.
inline bool valid_entry(const PheromoneEntry& e, uint32_t cells) {
  return e.cell < cells && e.value >= 0.0f && !std::isinf(e.value);
}

class PheromoneInbox;

namespace map_kernels {
// A whole catch-up from a 16-bit map into a 16-bit inbox of its layout
// (pheromone_map.cc): offers every cell changed since `since` in the tiles
// listed from tile t on (by `older`), marks them touched, returns the count.
int offer_list16(const uint16_t* stamps, const uint16_t* values, uint16_t* best, uint64_t* touched,
                 const uint32_t* tile_stamp, const int32_t* older, int32_t t, uint32_t since);
}  // namespace map_kernels

// The instruction set the map's tile kernels run on here, picked at load
// time: "x86-64-v4 (AVX-512)", "x86-64-v3 (AVX2)", "x86-64 (SSE2)" or
// "portable C++" on other architectures.
const char* tile_kernel_isa();

// Why a map left its 16-bit form.
enum class WideningReason : uint8_t {
  None,             // it never did
  StartedWide,      // it was made in its 32-bit form (AgentConfig::wide_map)
  FractionalValue,  // a value with a fraction came
  ValueAbove65535,
  StampAbove65535,
  Evaporation,      // evaporation makes every value fractional
};
// "started wide", "fractional value", "value above 65535", "stamp above
// 65535", "evaporation" ("" for None): the words of the result JSON.
const char* widening_text(WideningReason r);

// Why a map left its 16-bit form, and at which stamp.
struct MapWidening {
  uint32_t stamp = 0;  // 0: never widened
  WideningReason reason = WideningReason::None;
};

class PheromoneMap {
 public:
  // Where each grid cell lives: slots in tiles of kTile, a tile's stamp the
  // newest of its cells. Every placement is exact (no value read through a
  // map depends on it); a compact one, with the cells that get values close
  // together, makes a catch-up visit fewer tiles and the maps smaller.
  // Invariant: slot and cell are inverse on the grid's cells; the other
  // slots (padding) hold -1 and never a value.
  struct Layout {
    int width = 0, height = 0, tiles = 0;
    std::vector<uint32_t> slot;  // grid index -> slot
    std::vector<int32_t> cell;   // slot -> grid index, -1 for padding
  };
  static constexpr int kTile = 64;
  static constexpr uint32_t kNarrowMax = 65535;  // the largest narrow value or stamp

  // The plain layout, which needs nothing but the grid size: tiles of 8 x 8
  // cells, row-major tiles, row-major cells inside a tile. One per grid
  // size, shared.
  static std::shared_ptr<const Layout> tile_layout(int width, int height);
  // A compact layout: the cells `first` names (grid indices; say, the maze's
  // open cells, the only ones agents stand on) in Morton order, 64 to a
  // tile, then every other cell likewise in tiles of its own. Indices out of
  // the grid or repeated are ignored.
  static std::shared_ptr<const Layout> compact_layout(int width, int height, std::span<const int> first);

  PheromoneMap() = default;
  explicit PheromoneMap(int cells);  // a map of one row of `cells` cells
  // wide = true starts in the 32-bit form (for tests and comparisons).
  // layout: null for tile_layout(width, height); else one of that size.
  PheromoneMap(int width, int height, bool wide = false, std::shared_ptr<const Layout> layout = nullptr);

  int size() const { return cells_; }
  float value(int cell) const { return slot_value(layout_->slot[cell]); }
  bool known(int cell) const { return value(cell) > 0.0f; }
  uint32_t stamp(int cell) const { return slot_stamp(layout_->slot[cell]); }
  // Every value in grid order (a copy).
  std::vector<float> values() const;
  bool wide() const { return wide_; }
  const MapWidening& widening() const { return widening_; }

  // Adds tau at cell; the change is stamped `stamp` (stamps never decrease).
  void deposit(int cell, float tau, uint32_t stamp) {
    const uint32_t s = layout_->slot[cell];
    if (!wide_ && tau == 1.0f && stamp <= kNarrowMax && v16_[s] < kNarrowMax) {  // SPEC's tau, narrow
      if (v16_[s]++ == 0) ++known_version_;
      touch(s, stamp);
      return;
    }
    deposit_slot(s, tau, stamp);
  }
  // values[cell] = max(values[cell], value); true (and stamped) if it grew.
  bool merge(int cell, float value, uint32_t stamp) { return merge_slot(layout_->slot[cell], value, stamp); }
  void merge(std::span<const PheromoneEntry> entries, uint32_t stamp);
  // Multiplies every value by factor (stamps unchanged: it never adds
  // knowledge). Any factor but 1 widens the map (recorded at `stamp`, the
  // stamp of the tick's own changes).
  void scale(float factor, uint32_t stamp = 0);

  // Appends (cell, current value) for every cell whose latest change has a
  // stamp > since, in the map's tile order. since = 0 gives the whole
  // non-zero map (stamps start at 1).
  void changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const;
  // How many cells changed after `since` (the size of that catch-up).
  int count_since(uint32_t since) const;
  // The receiving side without payloads: raises `inbox` (made for a map of
  // this grid) to the value of every cell changed after `since`, and
  // returns the catch-up's size (count_since(since)). take() then merges
  // the inbox as receiving every payload offered to it would.
  int offer_since(uint32_t since, PheromoneInbox& inbox) const;  // inline below
  // Merges everything offered to `inbox` (cell-wise maximum, changes
  // stamped `stamp`) and empties it. Returns how many cells grew.
  int take(PheromoneInbox& inbox, uint32_t stamp);
  int known_count() const;
  // Changes whenever the set of known (non-zero) cells changes: a cache of
  // anything derived from that set (the way home) is valid while it holds.
  uint64_t known_version() const { return known_version_; }

  // True if `value` (a whole number <= 65535) and `stamp` fit the narrow form.
  static bool narrow_holds(float value, uint32_t stamp) {
    return stamp <= kNarrowMax && value >= 0.0f && value <= static_cast<float>(kNarrowMax) &&
           value == static_cast<float>(static_cast<uint32_t>(value));
  }

 private:
  bool merge_slot(uint32_t s, float value, uint32_t stamp) {
    if (!wide_) {
      const float v = static_cast<float>(v16_[s]);
      if (!(value > v)) return false;  // the common case; also rejects NaN
      if (!narrow_holds(value, stamp)) return merge_widened(s, value, stamp);
      if (v == 0.0f) ++known_version_;
      v16_[s] = static_cast<uint16_t>(value);
      touch(s, stamp);
      return true;
    }
    if (!(value > v32_[s])) return false;
    if (v32_[s] == 0.0f) ++known_version_;
    v32_[s] = value;
    touch(s, stamp);
    return true;
  }
  // A slot's value and stamp in either form.
  float slot_value(size_t s) const { return wide_ ? v32_[s] : static_cast<float>(v16_[s]); }
  uint32_t slot_stamp(size_t s) const { return wide_ ? s32_[s] : s16_[s]; }
  void touch(uint32_t slot, uint32_t stamp) {
    if (wide_) s32_[slot] = stamp; else s16_[slot] = static_cast<uint16_t>(stamp);
    const uint32_t t = slot / kTile;
    if (stamp <= tile_stamp_[t]) return;
    if (static_cast<int32_t>(t) == newest_) {
      tile_stamp_[t] = stamp;  // the common case: already at the front
      return;
    }
    raise(t, stamp);
  }
  void deposit_slot(uint32_t slot, float tau, uint32_t stamp);
  // Sets tile t's stamp to `stamp` (larger than its own) and moves it to
  // its place in the recency list: the front, since stamps never decrease.
  void raise(uint32_t t, uint32_t stamp);
  // Converts to the 32-bit form (exact), recording why at `stamp`.
  void widen(uint32_t stamp, WideningReason reason);
  bool merge_widened(uint32_t slot, float value, uint32_t stamp);

  // fn(tile) for every tile with a stamp > since, newest first.
  template <class Fn>
  void for_each_tile_since(uint32_t since, Fn fn) const {
    for (int32_t t = newest_; t >= 0 && tile_stamp_[t] > since; t = older_[t]) fn(static_cast<size_t>(t));
  }

  int offer_since_slow(uint32_t since, PheromoneInbox& inbox) const;

  friend class PheromoneInbox;
  std::shared_ptr<const Layout> layout_;
  int cells_ = 0;
  bool wide_ = false;
  // Per slot, in one of the two forms (the other is empty): the value and
  // the stamp of the latest change (0 = never). These arrays, the tiles'
  // and the inbox's come from map_memory's pool (see there).
  MapVector<uint16_t> v16_, s16_;
  MapVector<float> v32_;
  MapVector<uint32_t> s32_;
  MapVector<uint32_t> tile_stamp_; // per tile: the newest stamp of its cells
  // The tiles ever changed as a list by stamp, newest first, so a catch-up
  // visits only the tiles it sends: -1 ends the list.
  MapVector<int32_t> newer_, older_;
  int32_t newest_ = -1;
  uint64_t known_version_ = 0;
  MapWidening widening_;
};

// What a receiver is offered during one tick, kept per tile in its map's
// layout: the largest value offered for each cell (0: nothing). Offering is
// a maximum, so the order of offers never matters. Narrow (16-bit) until a
// value it cannot hold is offered.
// Invariant: a slot holds a non-zero value only if its tile is marked
// touched or the slot is listed as offered one by one.
class PheromoneInbox {
 public:
  PheromoneInbox() = default;
  explicit PheromoneInbox(const PheromoneMap& like);
  // Offers `value` for grid cell `cell`; ignored unless 0 <= cell < size.
  void offer(int cell, float value) {
    if (cell < 0 || cell >= cells_ || !(value > 0.0f)) return;
    const uint32_t s = layout_->slot[cell];
    if (!wide_ && !PheromoneMap::narrow_holds(value, 0)) widen();
    if (wide_) {
      if (b32_[s] == 0.0f) sparse_.push_back(s);  // merged one by one unless its tile is touched
      if (value > b32_[s]) b32_[s] = value;
    } else {
      if (b16_[s] == 0) sparse_.push_back(s);
      const auto v = static_cast<uint16_t>(value);
      if (v > b16_[s]) b16_[s] = v;
    }
  }
  bool empty() const;

 private:
  friend class PheromoneMap;
  void mark(size_t tile) { touched_[tile / 64] |= uint64_t{1} << (tile % 64); }
  float best(uint32_t slot) const { return wide_ ? b32_[slot] : static_cast<float>(b16_[slot]); }
  void widen();  // to 32-bit floats, keeping what was offered
  std::shared_ptr<const PheromoneMap::Layout> layout_;
  int cells_ = 0;
  bool wide_ = false;
  MapVector<uint16_t> b16_;         // per slot, narrow
  MapVector<float> b32_;            // per slot, wide
  MapVector<uint64_t> touched_;     // a bit per tile offered whole
  std::vector<uint32_t> sparse_;    // slots offered one by one
};

// Inline: the engine offers every catch-up through it; the common case (a
// narrow map into a narrow inbox of its layout) is one kernel call.
inline int PheromoneMap::offer_since(uint32_t since, PheromoneInbox& inbox) const {
  if (wide_ || inbox.wide_ || inbox.layout_ != layout_) return offer_since_slow(since, inbox);
  return map_kernels::offer_list16(s16_.data(), v16_.data(), inbox.b16_.data(), inbox.touched_.data(),
                                   tile_stamp_.data(), older_.data(), newest_, since);
}

}  // namespace antsar
