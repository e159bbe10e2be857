// fn(i) for i in [0, n) on `threads` threads, for loops whose every
// iteration touches only its own agent's state.
#pragma once

namespace antsar {

// One thread calls no OpenMP at all: a serial parallel region still costs
// a microsecond, several times a tick.
template <class Fn>
void for_each_agent(int n, int threads, Fn fn) {
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) fn(i);
}

}  // namespace antsar
