#include "launcher/sim/radio_cuts.h"

namespace antsar {

RadioCuts::RadioCuts(const LinkTable& links, const std::vector<FaultSpec>& faults) : base_(&links) {
  for (const FaultSpec& f : faults)
    if (f.kind == FaultSpec::Kind::Cut) cuts_.push_back(f);
}

const LinkTable& RadioCuts::at(int64_t tick) {
  std::vector<size_t> held;
  for (size_t k = 0; k < cuts_.size(); ++k)
    if (cuts_[k].holds(tick)) held.push_back(k);
  if (held.empty()) return *base_;
  std::unique_ptr<LinkTable>& t = made_[held];
  if (!t) {
    const int w = base_->grid().width();
    t = std::make_unique<LinkTable>(base_->without([&](int a, int b) {
      for (size_t k : held)
        if (cuts_[k].cuts(a % w, a / w, b % w, b / w)) return true;
      return false;
    }));
  }
  return *t;
}

}  // namespace antsar
