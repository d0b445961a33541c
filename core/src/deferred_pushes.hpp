// A queue of rainflow::Counter pushes, done later in one go (DeferredPushes::flush). The
// batched kernel's rainflow counting detects a block's turning points in vectors, queues
// the turned ones and pushes them every few hundred steps: a push's branches follow the
// signal, so no predictor learns them, and a counter is heap memory of its own lane, which
// a batch reaches several times while its lines are in the cache. (Pushing a body point's
// turns at once, amid the step, cost a block with a cab point about 7% of its time more
// than queueing them.) Nothing allocates or throws.
#pragma once

#include <bit>

#include "hydroride/rainflow.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace hydroride::detail {

class DeferredPushes {
 public:
  static constexpr int kCapacity = 1024;
  // Queues `point` for `counter` when `turned`, without a branch: the entry is written
  // either way and kept only for a turn. Needs a free entry (make_room()).
  [[gnu::always_inline]] void add(double point, rainflow::Counter* counter, bool turned) {
    points_[size_] = point;
    counters_[size_] = counter;
    size_ += turned ? 1 : 0;
  }
#if defined(__AVX512F__)
  // add() of eight points at once, those of `turned` in their order, compressed into place
  // (no branch, no loop over the bits), at entry `at`; returns the entry after them. A run
  // of them keeps the length in a register (a vector store may alias size_, so each would
  // reload it) and ends with resize(). Needs 8 free entries each.
  [[gnu::always_inline]] int add8(int at, __m512d points, __m512i counters, __mmask8 turned) {
    _mm512_storeu_pd(points_ + at, _mm512_maskz_compress_pd(turned, points));
    _mm512_storeu_si512(counters_ + at, _mm512_maskz_compress_epi64(turned, counters));
    return at + std::popcount(static_cast<unsigned>(turned));
  }
#endif
  [[gnu::always_inline]] int size() const { return size_; }
  [[gnu::always_inline]] void resize(int size) { size_ = size; }
  // Pushes what waits when fewer than `entries` entries are free.
  [[gnu::always_inline]] void make_room(int entries) {
    if (size_ > kCapacity - entries) flush();
  }
  // Pushes everything queued, in the order it came. Out of line, in lane_metrics.cpp: a
  // caller's loop stays small, and the one copy is the baseline's (the class is shared by
  // every kernel path, kernel_isa.hpp; its inline members are always inlined).
  void flush();

 private:
  double points_[kCapacity];
  rainflow::Counter* counters_[kCapacity];
  int size_ = 0;
};

}  // namespace hydroride::detail
