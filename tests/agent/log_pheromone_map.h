// The change-log pheromone map of the first engine, kept as the oracle the
// log-free map (agent/pheromone_map.h) is tested against: same values, same
// stamps, the same cells in every catch-up, the same gains.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "agent/pheromone_map.h"  // PheromoneEntry

namespace antsar::oracle {

class LogPheromoneMap {
 public:
  LogPheromoneMap() = default;
  explicit LogPheromoneMap(int cells);

  int size() const { return static_cast<int>(values_.size()); }
  float value(int cell) const { return values_[cell]; }
  bool known(int cell) const { return values_[cell] > 0.0f; }
  const std::vector<float>& values() const { return values_; }

  // Adds tau at cell; the change is stamped `stamp` (stamps never decrease).
  void deposit(int cell, float tau, uint32_t stamp);
  // values[cell] = max(values[cell], value); true (and logged) if it grew.
  bool merge(int cell, float value, uint32_t stamp) {
    if (!(value > values_[cell])) return false;  // the common case; also rejects NaN
    if (values_[cell] == 0.0f) ++known_version_;
    values_[cell] = value;
    log(cell, stamp);
    return true;
  }
  void merge(std::span<const PheromoneEntry> entries, uint32_t stamp);
  // Multiplies every value by factor (not logged: it never adds knowledge).
  void scale(float factor);

  // Appends (cell, current value) for every cell whose latest change has a
  // stamp > since, in order of change. since = 0 gives the whole non-zero map
  // (stamps start at 1).
  void changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const;
  // The same, also appending each entry's stamp to `stamps` (non-decreasing).
  void changes_since(uint32_t since, std::vector<PheromoneEntry>& out, std::vector<uint32_t>& stamps) const;
  // What a catch-up since `since` would add to `into`: appends (cell, value)
  // for every cell changed after `since` whose value exceeds into's, in
  // order of change, and returns how many cells changed after `since` (the
  // catch-up's size). Equal to changes_since() filtered by value >
  // into.value(cell), without copying the payload out. Cells beyond into's
  // size are counted but never gained.
  // `offered` (one value per cell of into, -1 where nothing was offered)
  // holds what earlier payloads of this tick already offered into; a cell is
  // gained only above that too, and `offered` is raised to each gain.
  int gains_since(uint32_t since, const LogPheromoneMap& into, std::span<float> offered,
                  std::vector<PheromoneEntry>& gains) const;
  int known_count() const;
  uint32_t stamp(int cell) const { return stamp_[cell]; }
  // Changes whenever the set of known (non-zero) cells changes: a cache of
  // anything derived from that set (the way home) is valid while it holds.
  uint64_t known_version() const { return known_version_; }

 private:
  // A catch-up reads only the log, front to back: each live entry carries
  // the cell's current value, so it needs no lookup in the map.
  struct LogEntry {
    uint32_t cell;  // kStale once a later entry supersedes it
    float value;    // the cell's value (kept current while the entry is live)
  };
  static constexpr uint32_t kStale = UINT32_MAX;
  void log(int cell, uint32_t stamp);
  void compact();
  size_t first_after(uint32_t since) const;  // index of the first log entry stamped > since

  std::vector<float> values_;
  std::vector<uint32_t> stamp_;      // stamp of the latest change per cell, 0 = never
  std::vector<uint32_t> entry_;      // index in log_ of each changed cell's live entry
  std::vector<LogEntry> log_;        // stamp order; stale entries removed by compact()
  std::vector<uint32_t> log_stamp_;  // the stamp of each log_ entry
  size_t live_ = 0;              // cells with a change (= live log entries)
  uint64_t known_version_ = 0;
};

inline LogPheromoneMap::LogPheromoneMap(int cells) : values_(cells, 0.0f), stamp_(cells, 0), entry_(cells, 0) {}

// A cell has at most one live log entry: the one whose stamp is its latest.
inline void LogPheromoneMap::log(int cell, uint32_t stamp) {
  if (stamp_[cell] == stamp && stamp != 0) {  // already logged at this stamp
    log_[entry_[cell]].value = values_[cell];
    return;
  }
  if (stamp_[cell] == 0) ++live_;
  else log_[entry_[cell]].cell = kStale;
  stamp_[cell] = stamp;
  entry_[cell] = static_cast<uint32_t>(log_.size());
  log_.push_back({static_cast<uint32_t>(cell), values_[cell]});
  log_stamp_.push_back(stamp);
  // Keep stale entries under a third of the log so scans stay cheap.
  if (log_.size() > live_ + live_ / 2 + 64) compact();
}

// Drops superseded entries; the survivors stay in stamp order.
inline void LogPheromoneMap::compact() {
  size_t kept = 0;
  for (size_t k = 0; k < log_.size(); ++k) {
    if (log_[k].cell == kStale) continue;
    log_[kept] = log_[k];
    log_stamp_[kept] = log_stamp_[k];
    entry_[log_[kept].cell] = static_cast<uint32_t>(kept);
    ++kept;
  }
  log_.resize(kept);
  log_stamp_.resize(kept);
}

inline size_t LogPheromoneMap::first_after(uint32_t since) const {
  return static_cast<size_t>(std::upper_bound(log_stamp_.begin(), log_stamp_.end(), since) - log_stamp_.begin());
}

inline void LogPheromoneMap::deposit(int cell, float tau, uint32_t stamp) {
  const bool was_known = values_[cell] > 0.0f;
  values_[cell] += tau;
  if (was_known != (values_[cell] > 0.0f)) ++known_version_;
  log(cell, stamp);
}

inline void LogPheromoneMap::merge(std::span<const PheromoneEntry> entries, uint32_t stamp) {
  for (const auto& e : entries) merge(static_cast<int>(e.cell), e.value, stamp);
}

inline void LogPheromoneMap::scale(float factor) {
  for (float& v : values_) {
    const bool was_known = v > 0.0f;
    v *= factor;
    if (was_known && !(v > 0.0f)) ++known_version_;  // evaporated to nothing
  }
  for (LogEntry& e : log_)
    if (e.cell != kStale) e.value = values_[e.cell];
}

inline void LogPheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const {
  for (size_t k = first_after(since); k < log_.size(); ++k) {
    if (log_[k].cell != kStale) out.push_back({log_[k].cell, log_[k].value});
  }
}

inline void LogPheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out,
                                 std::vector<uint32_t>& stamps) const {
  for (size_t k = first_after(since); k < log_.size(); ++k) {
    if (log_[k].cell == kStale) continue;
    out.push_back({log_[k].cell, log_[k].value});
    stamps.push_back(log_stamp_[k]);
  }
}

inline int LogPheromoneMap::gains_since(uint32_t since, const LogPheromoneMap& into, std::span<float> offered,
                              std::vector<PheromoneEntry>& gains) const {
  const uint32_t cells = static_cast<uint32_t>(std::min<size_t>(into.values_.size(), offered.size()));
  const float* theirs = into.values_.data();
  float* best = offered.data();
  const LogEntry* e = log_.data();
  const size_t end = log_.size();
  int changed = 0;
  for (size_t k = first_after(since); k < end; ++k) {
    const uint32_t c = e[k].cell;
    if (c == kStale) continue;
    ++changed;
    const float v = e[k].value;
    if (c < cells && v > theirs[c] && v > best[c]) {
      best[c] = v;
      gains.push_back({c, v});
    }
  }
  return changed;
}

inline int LogPheromoneMap::known_count() const {
  return static_cast<int>(std::count_if(values_.begin(), values_.end(), [](float v) { return v > 0.0f; }));
}

}  // namespace antsar::oracle
