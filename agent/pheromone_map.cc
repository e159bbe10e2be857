#include "agent/pheromone_map.h"

#include <algorithm>

namespace antsar {

PheromoneMap::PheromoneMap(int cells) : values_(cells, 0.0f), stamp_(cells, 0), entry_(cells, 0) {}

// A cell has at most one live log entry: the one whose stamp is its latest.
void PheromoneMap::log(int cell, uint32_t stamp) {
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
void PheromoneMap::compact() {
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

size_t PheromoneMap::first_after(uint32_t since) const {
  return static_cast<size_t>(std::upper_bound(log_stamp_.begin(), log_stamp_.end(), since) - log_stamp_.begin());
}

void PheromoneMap::deposit(int cell, float tau, uint32_t stamp) {
  const bool was_known = values_[cell] > 0.0f;
  values_[cell] += tau;
  if (was_known != (values_[cell] > 0.0f)) ++known_version_;
  log(cell, stamp);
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
  for (LogEntry& e : log_)
    if (e.cell != kStale) e.value = values_[e.cell];
}

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const {
  for (size_t k = first_after(since); k < log_.size(); ++k) {
    if (log_[k].cell != kStale) out.push_back({log_[k].cell, log_[k].value});
  }
}

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out,
                                 std::vector<uint32_t>& stamps) const {
  for (size_t k = first_after(since); k < log_.size(); ++k) {
    if (log_[k].cell == kStale) continue;
    out.push_back({log_[k].cell, log_[k].value});
    stamps.push_back(log_stamp_[k]);
  }
}

int PheromoneMap::gains_since(uint32_t since, const PheromoneMap& into, std::span<float> offered,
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

int PheromoneMap::known_count() const {
  return static_cast<int>(std::count_if(values_.begin(), values_.end(), [](float v) { return v > 0.0f; }));
}

}  // namespace antsar
