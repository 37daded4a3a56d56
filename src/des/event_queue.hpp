#pragma once
// The kernel's pending-event set: a 4-ary min-heap of 24-byte entries ordered by
// (time, key), where key packs the priority level above a 48-bit insertion sequence.
// A 4-ary heap halves the depth of a binary heap and keeps a node's children within two
// cache lines, which is what makes it beat std::priority_queue on large queues.
// Entries carry no handler: they name a kernel slot (see simulator.hpp).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "des/time.hpp"

namespace gremlins::des::detail {

struct QueueEntry {
  std::int64_t time_ns;
  std::uint64_t key;  // priority level << 48 | insertion sequence
  std::uint32_t slot;
};

constexpr bool earlier(const QueueEntry& a, const QueueEntry& b) {
  return a.time_ns < b.time_ns || (a.time_ns == b.time_ns && a.key < b.key);
}

class EventQueue {
 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const QueueEntry& top() const { return heap_.front(); }
  void reserve(std::size_t n) { heap_.reserve(n); }

  void push(const QueueEntry& e) {
    std::size_t hole = heap_.size();
    heap_.push_back(e);
    QueueEntry* h = heap_.data();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / kArity;
      if (!earlier(e, h[parent])) break;
      h[hole] = h[parent];
      hole = parent;
    }
    h[hole] = e;
  }

  void pop() {
    const QueueEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return;
    sift_down_from(0, last, n);
  }

  // Removes every entry for which drop(entry) is true and restores heap order in O(n).
  template <class Pred>
  void remove_if(Pred drop) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < heap_.size(); ++i) {
      if (!drop(heap_[i])) heap_[out++] = heap_[i];
    }
    heap_.resize(out);
    if (out < 2) return;
    for (std::size_t i = (out - 2) / kArity + 1; i-- > 0;) sift_down_from(i, heap_[i], out);
  }

 private:
  static constexpr std::size_t kArity = 4;

  void sift_down_from(std::size_t hole, const QueueEntry e, std::size_t n) {
    QueueEntry* h = heap_.data();
    for (;;) {
      const std::size_t first = hole * kArity + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (earlier(h[c], h[best])) best = c;
      }
      if (!earlier(h[best], e)) break;
      h[hole] = h[best];
      hole = best;
    }
    h[hole] = e;
  }

  std::vector<QueueEntry> heap_;
};

}  // namespace gremlins::des::detail
