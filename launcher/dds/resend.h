// Resend: when to write a lockstep stage's samples again while waiting.
//
// Under packet loss a lockstep stage waits for its slowest sample, and a
// sample lost with all its copies (CopiedWriter) is otherwise mended only
// by the reliable stream: a heartbeat, a NACK and a retransmission, each
// of which may be lost in turn, and heartbeats often enough to make that
// quick cost both cores in acknowledgements. Yet whoever waits in
// lockstep knows what it sent last and that the other side cannot go on
// without it: so it writes those samples' copies again
// (CopiedWriter::again), and a reader that had them drops them.
//
// A Resend times one kind of wait. The first resend comes when the wait
// has lasted half as long again as the quicker such waits (the lower
// quartile of the last kWindow, at least `floor`), the next ones after
// twice the gap before, up to `ceiling`. (The quartile, not the median:
// under loss half the waits may be ones a resend should have cut short.
// Measured, 10 agents at 300 per mille, 5 runs each: 1.5 x the quartile
// 243 ticks/s, 2 x the median 201.) A resend also comes when samples came
// since the last one (heard()) and then none for `quiet`: a stage's
// samples come in a burst, and what is missing after it is lost more often
// than late. Such a resend keeps the gap (the next one is a gap later).
// (Measured, 20 agents at 300 per mille with best-effort moves and
// batches: 142-162 ticks/s without it, 233-244 with 300 us; 2-3 runs.)
// Invariant: off (no copies), due() is never true and wake() is the limit
// it is given.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace antsar::dds {

class Resend {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr size_t kWindow = 15;

  explicit Resend(bool on, Clock::duration floor = std::chrono::microseconds(200),
                  Clock::duration ceiling = std::chrono::milliseconds(20),
                  Clock::duration quiet = std::chrono::microseconds(300))
      : on_(on), floor_(floor), ceiling_(ceiling), quiet_(quiet) {}

  // A wait begins at `now`.
  void begin(Clock::time_point now = Clock::now());
  // The wait ends at `now`: its length joins the window.
  void end(Clock::time_point now = Clock::now());
  // A sample of the stage came at `now`.
  void heard(Clock::time_point now = Clock::now());
  // The earlier of `limit` and the next resend (while waiting and on).
  Clock::time_point wake(Clock::time_point limit) const;
  // True once per resend that is due by `now` (counted; the next one is
  // scheduled); never while not waiting or off.
  bool due(Clock::time_point now = Clock::now());

  bool on() const { return on_; }
  uint64_t count() const { return count_; }
  // Resends due in this wait so far.
  int resends() const { return resends_; }
  // What a wait must last before its first resend.
  Clock::duration first_gap() const;

 private:
  bool on_;
  Clock::duration floor_, ceiling_, quiet_;
  bool waiting_ = false, heard_ = false;  // heard_: a sample came since the wait began or the last resend
  int resends_ = 0;
  Clock::time_point start_{}, next_{}, last_{};
  Clock::duration gap_{};
  std::array<Clock::duration, kWindow> window_{};
  size_t filled_ = 0, at_ = 0;
  uint64_t count_ = 0;
};

}  // namespace antsar::dds
