// The radio links in force at each tick under a schedule's cut windows
// (launcher/sim/fault_schedule.h): the maze's own link table while no cut holds,
// else a copy without the links the cuts in force part. The engine, the
// world-server's medium and the relay's mission all take their links from
// here, so a partition is the same in both engines.
// The tables it hands out live as long as it does (the medium and the
// mission keep pointers to them); the LinkTable it is made from must
// outlive it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "launcher/sim/fault_schedule.h"
#include "world/link_table.h"

namespace antsar {

class RadioCuts {
 public:
  // Keeps a pointer to `links` (the uncut table), which must outlive it;
  // the cut tables it makes are its own.
  RadioCuts(const LinkTable& links, const std::vector<FaultSpec>& faults);
  // The links of tick `tick`: `links`, or a cut table that lives as long as
  // this RadioCuts.
  const LinkTable& at(int64_t tick);
  bool any() const { return !cuts_.empty(); }

 private:
  const LinkTable* base_;
  std::vector<FaultSpec> cuts_;
  std::map<std::vector<size_t>, std::unique_ptr<LinkTable>> made_;  // cuts in force -> their table
};

}  // namespace antsar
