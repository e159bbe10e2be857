// Shared helpers for the antsar::dds tests. Every test uses its own
// domain id (kDomainBase + a per-test number) so that parallel ctest runs
// (each test is its own process) never hear each other.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

#include "idl/dds.h"
#include "idl/topics.h"

namespace antsar::dds::testing {

inline constexpr dds_domainid_t kDomainBase = 100;

using namespace std::chrono_literals;

// Takes from r until pred(sample, info) has been true once or timeout.
template <class T>
bool take_until(Reader<T>& r, std::chrono::milliseconds timeout,
                const std::function<bool(const T&, const SampleInfo&)>& pred,
                bool include_invalid = false) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool hit = false;
  while (!hit) {
    auto f = [&](const T& s, const SampleInfo& i) {
      if (!hit && pred(s, i)) hit = true;
    };
    if (include_invalid)
      r.take_all(f);
    else
      r.take(f);
    if (hit) break;
    if (!r.wait_until(deadline)) {
      // one last look
      if (include_invalid)
        r.take_all(f);
      else
        r.take(f);
      break;
    }
  }
  return hit;
}

}  // namespace antsar::dds::testing
