#include "launcher/dds/copies.h"

#include <atomic>
#include <stdexcept>

namespace antsar::dds {

uint32_t next_writer_serial() {
  static std::atomic<uint32_t> last{0};
  const uint32_t s = ++last;
  if (s > kMaxWriterSerial) throw std::length_error("more than 2^20 copied writers in one process");
  return s;
}

size_t CopyOrder::Hash::operator()(const Key& k) const noexcept {
  uint64_t a = 0, b = 0;
  std::memcpy(&a, k.participant.data(), 8);
  std::memcpy(&b, k.participant.data() + 8, 8);
  uint64_t h = (a ^ (b * 0x9E3779B97F4A7C15ull)) + k.serial * 0xBF58476D1CE4E5B9ull;
  return static_cast<size_t>(h ^ (h >> 29));
}

bool best_effort(const Qos& qos) {
  dds_reliability_kind_t kind;
  dds_duration_t blocking;
  return qos.get() && dds_qget_reliability(qos.get(), &kind, &blocking) && kind == DDS_RELIABILITY_BEST_EFFORT;
}

namespace {
uint32_t serial_of(dds_time_t ts) { return static_cast<uint32_t>(static_cast<uint64_t>(ts) >> kCopyNumberBits); }
uint32_t number_of(dds_time_t ts) { return static_cast<uint32_t>(static_cast<uint64_t>(ts)); }
// A writer without copies stamps the time (serial about 4e8): not a stream.
bool stamped(dds_time_t ts) { return ts > 0 && serial_of(ts) >= 1 && serial_of(ts) <= kMaxWriterSerial && number_of(ts) >= 1; }
}  // namespace

bool CopyOrder::unordered(const std::array<uint8_t, 16>& participant, dds_time_t ts, bool copy) {
  if (!stamped(ts)) {
    dropped_ += copy;
    return !copy;  // a main sample untracked, as without copies
  }
  const Key key{participant, serial_of(ts)};
  const uint32_t k = number_of(ts);
  const auto it = next_.find(key);
  if (it == next_.end()) {
    if (next_.size() >= kMaxStreams) {  // untracked: as for reliable() and copy() without gaps
      dropped_ += copy;
      return !copy;
    }
    next_.emplace(key, Stream{k + 1, 1});
    return true;
  }
  Stream& s = it->second;
  if (k >= s.next) {
    const uint32_t shift = k + 1 - s.next;
    s.seen = (shift >= 64 ? 0 : s.seen << shift) | 1;
    s.next = k + 1;
    return true;
  }
  const uint32_t back = s.next - 1 - k;
  if (back >= kWindow || (s.seen >> back & 1)) {
    ++dropped_;
    return false;
  }
  s.seen |= uint64_t{1} << back;
  return true;
}

bool CopyOrder::reliable(const std::array<uint8_t, 16>& participant, dds_time_t ts) {
  if (gaps_) return unordered(participant, ts, false);
  if (!stamped(ts)) return true;
  const Key key{participant, serial_of(ts)};
  const uint32_t k = number_of(ts);
  const auto it = next_.find(key);
  if (it == next_.end()) {
    if (next_.size() < kMaxStreams) next_.emplace(key, Stream{k + 1});  // else untracked, as without copies
    return true;
  }
  if (k < it->second.next) {  // a copy of it went on
    ++dropped_;
    return false;
  }
  it->second.next = k + 1;
  return true;
}

bool CopyOrder::had(const std::array<uint8_t, 16>& participant, dds_time_t ts) const {
  if (!stamped(ts)) return false;
  const auto it = next_.find(Key{participant, serial_of(ts)});
  if (it == next_.end() || number_of(ts) >= it->second.next) return false;
  const uint32_t back = it->second.next - 1 - number_of(ts);
  return !gaps_ || back >= kWindow || (it->second.seen >> back & 1);
}

bool CopyOrder::copy(const std::array<uint8_t, 16>& participant, dds_time_t ts) {
  if (gaps_) return unordered(participant, ts, true);
  if (!stamped(ts)) {
    ++dropped_;
    return false;
  }
  const Key key{participant, serial_of(ts)};
  const uint32_t k = number_of(ts);
  const auto it = next_.find(key);
  const bool next = it == next_.end() ? k == 1 && next_.size() < kMaxStreams : k == it->second.next;
  if (!next) {  // a second copy, or ahead of one not here yet: its reliable sample comes in order
    ++dropped_;
    return false;
  }
  if (it == next_.end()) next_.emplace(key, Stream{k + 1});
  else it->second.next = k + 1;
  return true;
}

}  // namespace antsar::dds
