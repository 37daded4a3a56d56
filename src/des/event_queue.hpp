#pragma once
// The kernel's pending-event set: a small 4-ary min-heap of the near future in front of
// time buckets for the rest (a two-tier "lazy" calendar in the spirit of the ladder
// queue), over 16-byte entries.
//
// An entry is (time, word) compared as one unsigned 128-bit number, where
//   word = priority level (8 bits) << 56 | insertion sequence (30 bits) << 26 | slot (26 bits)
// so the order is (time, priority, sequence); the slot bits never decide because
// sequences of pending events are unique. Times are >= 0 (the clock starts at 0 and never
// runs backwards), so they compare as unsigned.
//
// Heap layout: the array is 64-byte aligned and entry k lives at position k + 3, so the
// four children of every node (positions 4k+4 .. 4k+7) fill exactly one cache line.
//
// Tiers: the heap holds exactly the entries with time < horizon; entries at or after it
// wait unsorted in buckets of a fixed power-of-two width (appended, a sequential write),
// and entries beyond the last bucket in an overflow list. When the heap runs dry the next
// non-empty bucket is heapified into it; when the buckets run out, the overflow is spread
// over new buckets sized from its own count and time span (about kPerBucket entries a
// bucket). Every entry is moved O(1) times and heap operations act on a heap of about a
// bucket's size that stays in cache, so a pop no longer costs a cache miss per level of a
// million-entry heap. The order is exactly the heap's (time, priority, sequence): the
// tiers only decide when an entry enters the heap, never which of two entries goes first.
// Skewed time distributions degrade it gracefully to the plain heap (one bucket), and a
// queue of at most kDirect entries skips the buckets altogether (it fits in cache).
//
// The sequence space (2^30) is renumbered when it runs out (renumber()), keeping FIFO
// order exact however long a run is.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "des/page_buffer.hpp"

namespace gremlins::des::detail {

inline constexpr unsigned kSlotBits = 26;
inline constexpr unsigned kSequenceBits = 30;
inline constexpr std::uint64_t kSlotMask = (std::uint64_t{1} << kSlotBits) - 1;
inline constexpr std::uint64_t kSequenceMask = (std::uint64_t{1} << kSequenceBits) - 1;

struct QueueEntry {
  std::uint64_t time_ns;
  std::uint64_t word;

  static constexpr QueueEntry make(std::int64_t t, std::uint8_t level, std::uint64_t seq,
                                   std::uint32_t slot) {
    return {static_cast<std::uint64_t>(t),
            (std::uint64_t{level} << 56) | ((seq & kSequenceMask) << kSlotBits) | slot};
  }
  constexpr std::int64_t time() const { return static_cast<std::int64_t>(time_ns); }
  constexpr std::uint8_t level() const { return static_cast<std::uint8_t>(word >> 56); }
  constexpr std::uint64_t sequence() const { return (word >> kSlotBits) & kSequenceMask; }
  constexpr std::uint32_t slot() const { return static_cast<std::uint32_t>(word & kSlotMask); }
  constexpr unsigned __int128 key() const {
    return (static_cast<unsigned __int128>(time_ns) << 64) | word;
  }
};

constexpr bool earlier(const QueueEntry& a, const QueueEntry& b) {
  return a.key() < b.key();
}

// 4-ary min-heap of QueueEntry (layout described above).
class QuadHeap {
 public:
  QuadHeap() { grow(64); }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  const QueueEntry& top() const { return at(0); }
  void reserve(std::size_t n) {
    if (n + kOffset > capacity_) grow(n + kOffset);
  }

  void push(const QueueEntry& e) {
    if (size_ + kOffset == capacity_) grow(2 * capacity_);
    std::size_t hole = size_++;
    const auto k = e.key();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / kArity;
      if (!(k < at(parent).key())) break;
      at(hole) = at(parent);
      hole = parent;
    }
    at(hole) = e;
  }

  // Bottom-up: the hole left by the root runs down the smaller children to a leaf, then
  // the last entry (which usually belongs near the bottom) rises from there. That saves
  // the comparison with the moving entry at every level of the descent.
  void pop() {
    --size_;
    if (size_ == 0) return;
    const QueueEntry e = at(size_);
    QueueEntry* h = data() + kOffset;
    std::size_t hole = 0;
    for (;;) {
      const std::size_t first = hole * kArity + 1;
      std::size_t best;
      if (first + kArity <= size_) {
        // A full group of four: a two-round tournament of independent comparisons.
        const std::size_t a = first + (h[first + 1].key() < h[first].key());
        const std::size_t b = first + 2 + (h[first + 3].key() < h[first + 2].key());
        best = h[b].key() < h[a].key() ? b : a;
      } else if (first < size_) {
        best = first;
        for (std::size_t c = first + 1; c < size_; ++c) {
          if (h[c].key() < h[best].key()) best = c;
        }
      } else {
        break;
      }
      h[hole] = h[best];
      hole = best;
    }
    const auto k = e.key();
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / kArity;
      if (!(k < h[parent].key())) break;
      h[hole] = h[parent];
      hole = parent;
    }
    h[hole] = e;
  }

  // Removes every entry for which drop(entry) is true and restores heap order in O(n).
  template <class Pred>
  void remove_if(Pred drop) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      if (!drop(at(i))) at(out++) = at(i);
    }
    size_ = out;
    if (size_ < 2) return;
    for (std::size_t i = (size_ - 2) / kArity + 1; i-- > 0;) sift_down(i, at(i));
  }

  // Adds entries [first, last) to an empty heap in O(n) (Floyd's heap construction).
  void assign(const QueueEntry* first, const QueueEntry* last) {
    const auto n = static_cast<std::size_t>(last - first);
    if (n + kOffset > capacity_) grow(std::max(2 * capacity_, n + kOffset));
    std::memcpy(&at(0), first, n * sizeof(QueueEntry));
    size_ = n;
    if (size_ < 2) return;
    for (std::size_t i = (size_ - 2) / kArity + 1; i-- > 0;) sift_down(i, at(i));
  }

  // The root and its children (the next event and the candidates for the one after it).
  const QueueEntry* head(std::size_t& n) const {
    n = std::min<std::size_t>(size_, kArity + 1);
    return &at(0);
  }
  // Appends every entry to `out` (in heap order) and empties the heap.
  void drain_into(std::vector<QueueEntry>& out) {
    out.insert(out.end(), &at(0), &at(0) + size_);
    size_ = 0;
  }

 private:
  static constexpr std::size_t kArity = 4;
  static constexpr std::size_t kOffset = 3;  // aligns each group of 4 children to 64 bytes

  QueueEntry& at(std::size_t k) { return data()[k + kOffset]; }
  const QueueEntry& at(std::size_t k) const { return data()[k + kOffset]; }
  QueueEntry* data() const { return static_cast<QueueEntry*>(buffer_.data()); }

  void grow(std::size_t capacity) {
    PageBuffer next(capacity * sizeof(QueueEntry));
    if (size_ > 0) std::memcpy(next.data(), buffer_.data(), (size_ + kOffset) * sizeof(QueueEntry));
    buffer_ = std::move(next);
    capacity_ = capacity;
  }

  void sift_down(std::size_t hole, const QueueEntry e) {
    const auto k = e.key();
    QueueEntry* h = data() + kOffset;
    for (;;) {
      const std::size_t first = hole * kArity + 1;
      if (first >= size_) break;
      std::size_t best = first;
      auto best_key = h[first].key();
      const std::size_t end = std::min(first + kArity, size_);
      for (std::size_t c = first + 1; c < end; ++c) {
        const auto ck = h[c].key();
        if (ck < best_key) {
          best = c;
          best_key = ck;
        }
      }
      if (!(best_key < k)) break;
      h[hole] = h[best];
      hole = best;
    }
    h[hole] = e;
  }

  PageBuffer buffer_;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

class EventQueue {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  // Invariant: the heap is non-empty whenever the queue is.
  const QueueEntry& top() const { return near_.top(); }
  // Entries that will be at the top soon (for prefetching their handlers).
  const QueueEntry* head(std::size_t& n) const { return near_.head(n); }
  void reserve(std::size_t n) { overflow_.reserve(n); }

  void push(const QueueEntry& e) {
    ++size_;
    if (e.time_ns < horizon_) {
      near_.push(e);
      return;
    }
    if (e.time_ns < limit_) {
      buckets_[(e.time_ns - base_) >> shift_].push_back(e);
    } else {
      overflow_.push_back(e);
    }
    if (near_.empty()) refill();
  }

  void pop() {
    near_.pop();
    --size_;
    if (near_.empty() && size_ > 0) refill();
  }

  template <class Pred>
  void remove_if(Pred drop) {
    std::size_t removed = 0;
    const auto filter = [&](std::vector<QueueEntry>& v) {
      const auto end = std::remove_if(v.begin(), v.end(), drop);
      removed += static_cast<std::size_t>(v.end() - end);
      v.erase(end, v.end());
    };
    const std::size_t before = near_.size();
    near_.remove_if(drop);
    removed += before - near_.size();
    for (std::size_t b = cursor_; b < bucket_count_; ++b) filter(buckets_[b]);
    filter(overflow_);
    size_ -= removed;
    if (near_.empty() && size_ > 0) refill();
  }

  // Reassigns sequences 0..size-1 in the current order and returns the next free one.
  std::uint64_t renumber() {
    std::vector<QueueEntry> all;
    all.reserve(size_);
    near_.drain_into(all);
    for (std::size_t b = cursor_; b < bucket_count_; ++b) {
      all.insert(all.end(), buckets_[b].begin(), buckets_[b].end());
      buckets_[b].clear();
    }
    all.insert(all.end(), overflow_.begin(), overflow_.end());
    std::sort(all.begin(), all.end(), earlier);
    for (std::size_t i = 0; i < all.size(); ++i) {
      all[i] = QueueEntry::make(all[i].time(), all[i].level(), i, all[i].slot());
    }
    overflow_ = std::move(all);
    cursor_ = bucket_count_ = 0;
    horizon_ = limit_ = 0;
    if (size_ > 0) refill();
    return size_;
  }

 private:
  static constexpr std::size_t kPerBucket = 48;
  static constexpr std::size_t kMaxBuckets = std::size_t{1} << 16;
  static constexpr std::size_t kDirect = 4096;  // at most this many: no buckets

  // Moves the next non-empty bucket into the heap, re-bucketing the overflow when the
  // buckets are used up. Precondition: the heap is empty and the queue is not.
  void refill() {
    for (;;) {
      while (cursor_ < bucket_count_) {
        std::vector<QueueEntry>& b = buckets_[cursor_++];
        horizon_ += std::uint64_t{1} << shift_;
        if (b.empty()) continue;
        near_.assign(b.data(), b.data() + b.size());
        b.clear();
        return;
      }
      rebucket();
      if (!near_.empty()) return;
    }
  }

  void rebucket() {
    std::uint64_t lo = ~std::uint64_t{0}, hi = 0;
    for (const QueueEntry& e : overflow_) {
      lo = std::min(lo, e.time_ns);
      hi = std::max(hi, e.time_ns);
    }
    if (overflow_.size() <= kDirect) {
      // Small queues fit in cache as a plain heap; buckets would only add copying.
      near_.assign(overflow_.data(), overflow_.data() + overflow_.size());
      overflow_.clear();
      cursor_ = bucket_count_ = 0;
      horizon_ = limit_ = hi + 1;
      return;
    }
    const std::size_t want = std::clamp<std::size_t>(overflow_.size() / kPerBucket, 1, kMaxBuckets);
    const std::uint64_t span = hi - lo + 1;
    shift_ = 0;
    while ((std::uint64_t{want} << shift_) < span) ++shift_;
    bucket_count_ = static_cast<std::size_t>(((span - 1) >> shift_) + 1);
    if (buckets_.size() < bucket_count_) buckets_.resize(bucket_count_);
    base_ = horizon_ = lo;
    limit_ = lo + (std::uint64_t{bucket_count_} << shift_);
    cursor_ = 0;
    for (const QueueEntry& e : overflow_) buckets_[(e.time_ns - base_) >> shift_].push_back(e);
    overflow_.clear();
  }

  QuadHeap near_;
  std::vector<std::vector<QueueEntry>> buckets_;
  std::vector<QueueEntry> overflow_;
  std::size_t size_ = 0;
  std::size_t cursor_ = 0;        // next bucket to move into the heap
  std::size_t bucket_count_ = 0;  // buckets in use
  unsigned shift_ = 0;            // bucket width = 2^shift_ ns
  std::uint64_t base_ = 0;        // start of bucket 0
  std::uint64_t horizon_ = 0;     // the heap holds exactly the entries before this time
  std::uint64_t limit_ = 0;       // end of the last bucket; later entries overflow
};

}  // namespace gremlins::des::detail
