#include "agent/pheromone_map.h"

#include <algorithm>

namespace antsar {

PheromoneMap::PheromoneMap(int cells) : values_(cells, 0.0f), stamp_(cells, 0) {}

// A cell has at most one live log entry: the one whose stamp is its latest.
void PheromoneMap::log(int cell, uint32_t stamp) {
  if (stamp_[cell] == stamp && stamp != 0) return;  // already logged at this stamp
  if (stamp_[cell] == 0) ++live_;
  stamp_[cell] = stamp;
  log_.push_back({stamp, static_cast<uint32_t>(cell)});
  // Keep stale entries under a third of the log so scans stay cheap.
  if (log_.size() > live_ + live_ / 2 + 64) compact();
}

// Drops superseded entries; the survivors stay in stamp order.
void PheromoneMap::compact() {
  std::erase_if(log_, [this](const LogEntry& e) { return stamp_[e.cell] != e.stamp; });
}

void PheromoneMap::deposit(int cell, float tau, uint32_t stamp) {
  values_[cell] += tau;
  log(cell, stamp);
}

void PheromoneMap::merge(std::span<const PheromoneEntry> entries, uint32_t stamp) {
  for (const auto& e : entries) merge(static_cast<int>(e.cell), e.value, stamp);
}

void PheromoneMap::scale(float factor) {
  for (float& v : values_) v *= factor;
}

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out) const {
  auto first = std::upper_bound(log_.begin(), log_.end(), since,
                                [](uint32_t s, const LogEntry& e) { return s < e.stamp; });
  for (auto it = first; it != log_.end(); ++it) {
    if (stamp_[it->cell] == it->stamp) out.push_back({it->cell, values_[it->cell]});
  }
}

void PheromoneMap::changes_since(uint32_t since, std::vector<PheromoneEntry>& out,
                                 std::vector<uint32_t>& stamps) const {
  auto first = std::upper_bound(log_.begin(), log_.end(), since,
                                [](uint32_t s, const LogEntry& e) { return s < e.stamp; });
  for (auto it = first; it != log_.end(); ++it) {
    if (stamp_[it->cell] != it->stamp) continue;
    out.push_back({it->cell, values_[it->cell]});
    stamps.push_back(it->stamp);
  }
}

int PheromoneMap::known_count() const {
  return static_cast<int>(std::count_if(values_.begin(), values_.end(), [](float v) { return v > 0.0f; }));
}

}  // namespace antsar
