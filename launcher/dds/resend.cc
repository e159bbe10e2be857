#include "launcher/dds/resend.h"

#include <algorithm>

namespace antsar::dds {

Resend::Clock::duration Resend::first_gap() const {
  if (filled_ == 0) return std::max(floor_, Clock::duration(std::chrono::milliseconds(2)));
  std::array<Clock::duration, kWindow> w = window_;
  const auto low = w.begin() + static_cast<std::ptrdiff_t>(filled_ / 4);
  std::nth_element(w.begin(), low, w.begin() + static_cast<std::ptrdiff_t>(filled_));
  return std::clamp(*low + *low / 2, floor_, ceiling_);
}

void Resend::begin(Clock::time_point now) {
  if (!on_) return;
  waiting_ = true;
  heard_ = false;
  resends_ = 0;
  start_ = now;
  gap_ = first_gap();
  next_ = now + gap_;
}

void Resend::end(Clock::time_point now) {
  if (!on_ || !waiting_) return;
  waiting_ = false;
  window_[at_] = now - start_;
  at_ = (at_ + 1) % kWindow;
  filled_ = std::min(filled_ + 1, kWindow);
}

void Resend::heard(Clock::time_point now) {
  if (!on_ || !waiting_) return;
  heard_ = true;
  last_ = now;
}

Resend::Clock::time_point Resend::wake(Clock::time_point limit) const {
  if (!on_ || !waiting_) return limit;
  return std::min({limit, next_, heard_ ? last_ + quiet_ : next_});
}

bool Resend::due(Clock::time_point now) {
  if (!on_ || !waiting_) return false;
  const bool quiet = heard_ && now >= last_ + quiet_;
  if (now < next_ && !quiet) return false;
  ++count_;
  ++resends_;
  heard_ = false;
  if (now >= next_) gap_ = std::min(2 * gap_, ceiling_);
  next_ = now + gap_;
  return true;
}

}  // namespace antsar::dds
