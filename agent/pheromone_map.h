// An agent's pheromone map: one value per grid cell, merged with peers by
// cell-wise maximum, with a change log that answers "every cell changed
// since stamp s" for catch-up exchanges.
// Invariants: values are >= 0 and only open cells the agent has heard of are
// non-zero; merge is idempotent, commutative and associative; the log holds
// every changed cell with the stamp of its latest change and its current
// value, in stamp order (superseded entries are marked, then compacted away).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace antsar {

struct PheromoneEntry {
  uint32_t cell;  // grid index
  float value;
  friend bool operator==(const PheromoneEntry&, const PheromoneEntry&) = default;
};

class PheromoneMap {
 public:
  PheromoneMap() = default;
  explicit PheromoneMap(int cells);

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
  int gains_since(uint32_t since, const PheromoneMap& into, std::span<float> offered,
                  std::vector<PheromoneEntry>& gains) const;
  int known_count() const;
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

}  // namespace antsar
