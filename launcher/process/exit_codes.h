// The exit codes of a run's processes that their launcher reads (besides
// 0 done, 1 a run that failed for a scenario reason, 2 an error).
#pragma once

namespace antsar {

// A secured process refused to start: a bad or missing certificate, key or
// document, or Cyclone refused them.
inline constexpr int kRefusedExit = 4;
// The world-server's start-up deadline passed with agents (or the relay)
// missing: the run never started (a host that never came).
inline constexpr int kNotAllReadyExit = 5;

}  // namespace antsar
