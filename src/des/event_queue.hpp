#pragma once
// The kernel's pending-event set over 16-byte entries: time buckets for the future, the
// current bucket sorted into a "run" that is consumed front to back, and a small 4-ary
// min-heap beside the run for entries scheduled into the time the run already covers (a
// lazy calendar queue in the spirit of the ladder queue).
//
// An entry is (time, word) compared as one unsigned 128-bit number, where
//   word = priority level (8 bits) << 56 | insertion sequence (30 bits) << 26 | slot (26 bits)
// so the order is (time, priority, sequence); the slot bits never decide because
// sequences of pending events are unique. Times are >= 0 (the clock starts at 0 and never
// runs backwards), so they compare as unsigned.
//
// Tiers
// - Buckets: 2^shift ns wide, covering [base, limit). An entry at or after the horizon
//   (the end of the current run's bucket) is appended to its bucket unsorted: one
//   sequential write, no comparison. Entries at or after `limit` go to an overflow list.
// - The run: when the run and side heap are used up, the next non-empty bucket is sorted
//   into the run. The sort is a stable counting sort on the top bits of the time offset
//   within the bucket (two to four sub-buckets an entry, at most 2^kMaxRadixBits), which
//   leaves only entries that share a sub-bucket out of order, followed by an insertion
//   sort that fixes those (and orders equal times by priority and sequence). A bucket
//   filled by pushes is in push order, so FIFO ties are already in order and cost
//   nothing (after a rebuild or renumber they may not be: that costs time, not order).
//   A crowded sub-bucket (more than kCrowded entries: equal times with mixed
//   priorities, or a bucket much wider than its entries' spread) that is out of order
//   is sorted with std::sort instead, so a run never costs more than O(n log n).
// - The side heap: an entry pushed before the horizon (into the time the run covers)
//   goes to a 4-ary heap beside the run; top() is the smaller of the two fronts. If it
//   outgrows max(kSideMin, size / kSideFraction) entries while the run and it hold at most
//   size / kMergeFraction entries, only the current bucket is crowded (pushes into its
//   own time: a thousand receivers' events within one packet), and the side heap is
//   sorted and merged into the run, the other tiers untouched. Otherwise the buckets no
//   longer fit the times being scheduled (at the start of a run the first entry alone
//   shapes them), and every tier is rebuilt from all entries: O(size) once per
//   size / kSideFraction pushes.
// - When the buckets run out, the overflow is spread over new buckets sized from its
//   own count and time span (about kPerBucket entries a bucket, at most kMaxBuckets),
//   but never more than 2^kSkewBits times coarser than its median suggests: a few
//   far-future events (an end-of-run timer) then stay in the overflow instead of making
//   the first bucket hold everything.
// Entries move between tiers O(1) times amortised per push (a rebuild or renumber moves
// them all). The order is exactly (time, priority, sequence): the tiers only decide when
// an entry is sorted, never which of two goes first.
//
// Heap layout: the array is 64-byte aligned and entry k lives at position k + 3, so the
// four children of every node (positions 4k+4 .. 4k+7) fill exactly one cache line.
//
// The sequence space (2^30) is renumbered when it runs out (renumber()), keeping FIFO
// order exact however long a run is.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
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
// earlier() as a function object, for the standard algorithms: passed as a function it
// is called through a pointer for every comparison of a sort.
struct Earlier {
  constexpr bool operator()(const QueueEntry& a, const QueueEntry& b) const {
    return a.key() < b.key();
  }
};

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
  // Precondition: !empty().
  const QueueEntry& top() const { return from_run_ ? run_[cur_] : side_.top(); }
  // The entry `k` places after the run's front, if the run has it (a prefetch hint: the
  // side heap may hold the top or entries in between); nullptr otherwise.
  const QueueEntry* ahead(std::size_t k) const {
    return cur_ + k < run_size_ ? &run_[cur_ + k] : nullptr;
  }
  void reserve(std::size_t n) { overflow_.reserve(n); }
  // How often the side heap outgrew its share: merged into the run, or every tier rebuilt.
  std::uint64_t side_merges() const { return side_merges_; }
  std::uint64_t rebuilds() const { return rebuilds_; }

  // The common cases (an entry for a bucket; popping from the run while the side heap is
  // empty) are inline; the rest is out of line.
  void push(const QueueEntry& e) {
    // horizon_ <= limit_, so one unsigned comparison tests horizon_ <= time < limit_.
    if (e.time_ns - horizon_ < limit_ - horizon_ && size_ != 0) [[likely]] {
      buckets_[(e.time_ns - base_) >> shift_].push_back(e);
      ++size_;
      return;
    }
    push_elsewhere(e);
  }

  void pop() {
    --size_;
    if (from_run_ && ++cur_ < run_size_ && side_.empty()) [[likely]]
      return;
    pop_rest();
  }

  template <class Pred>
  void remove_if(Pred drop) {
    std::size_t removed = 0;
    const auto filter = [&](std::vector<QueueEntry>& v) {
      const auto end = std::remove_if(v.begin(), v.end(), drop);
      removed += static_cast<std::size_t>(v.end() - end);
      v.erase(end, v.end());
    };
    std::size_t kept = 0;
    for (std::size_t i = cur_; i < run_size_; ++i) {
      if (!drop(run_[i])) run_[kept++] = run_[i];
    }
    removed += run_size_ - cur_ - kept;
    cur_ = 0;
    run_size_ = kept;
    const std::size_t before = side_.size();
    side_.remove_if(drop);
    removed += before - side_.size();
    for (std::size_t b = cursor_; b < bucket_count_; ++b) filter(buckets_[b]);
    filter(overflow_);
    size_ -= removed;
    if (run_size_ == 0 && side_.empty() && size_ > 0) refill();
    select();
  }

  // Reassigns sequences 0..size-1 in the current order and returns the next free one.
  std::uint64_t renumber() {
    gather_into_overflow();
    std::sort(overflow_.begin(), overflow_.end(), Earlier{});
    for (std::size_t i = 0; i < overflow_.size(); ++i) {
      const QueueEntry& e = overflow_[i];
      overflow_[i] = QueueEntry::make(e.time(), e.level(), i, e.slot());
    }
    if (size_ > 0) refill();
    select();
    return size_;
  }

 private:
  // Target entries a bucket when the overflow is spread (front buckets end up holding
  // more: they also receive the entries scheduled while the clock approaches them).
  static constexpr std::size_t kPerBucket = 16;
  static constexpr std::size_t kMaxBuckets = std::size_t{1} << 18;
  // Buckets of at most this many entries skip the counting sort (insertion sort only).
  static constexpr std::size_t kSmallRun = 8;
  // Counting-sort sub-buckets: 2^(bit_width(n) + kRadixExtraBits) for n entries, at most
  // 2^kMaxRadixBits (and never finer than 1 ns).
  static constexpr unsigned kRadixExtraBits = 1;
  static constexpr unsigned kMaxRadixBits = 12;
  // Sub-buckets of more entries than this are sorted with std::sort (if out of order).
  static constexpr std::size_t kCrowded = 32;
  // Bucket width: never more than 2^kSkewBits times the width that would put half the
  // entries in the first half of the buckets (estimated from a sample of kSample times),
  // so that one far-future event cannot make the first bucket hold everything.
  static constexpr unsigned kSkewBits = 3;
  static constexpr std::size_t kSample = 255;
  // The side heap may grow to max(kSideMin, size / kSideFraction) entries; beyond that
  // all tiers are rebuilt (rebuild()).
  static constexpr std::size_t kSideMin = 64;
  static constexpr std::size_t kSideFraction = 8;
  // ... unless the run and the side heap hold at most size / kMergeFraction entries: then
  // the buckets fit and only the current one is crowded by pushes into its own time, and
  // the side heap is merged into the run instead (merge_side()).
  static constexpr std::size_t kMergeFraction = 2;

  [[gnu::noinline]] void push_elsewhere(const QueueEntry& e) {
    if (e.time_ns < horizon_) {
      side_.push(e);
      ++size_;
      if (side_.size() > std::max(kSideMin, size_ / kSideFraction)) {
        if (run_size_ - cur_ + side_.size() <= size_ / kMergeFraction) {
          merge_side();
        } else {
          rebuild();
        }
      } else {
        select();
      }
      return;
    }
    if (e.time_ns < limit_) {
      buckets_[(e.time_ns - base_) >> shift_].push_back(e);
    } else {
      overflow_.push_back(e);
    }
    ++size_;
    if (size_ == 1) {
      refill();
      select();
    }
  }

  // pop() after the front was taken from the run (cur_ already advanced) or not yet
  // taken from the side heap.
  [[gnu::noinline]] void pop_rest() {
    if (!from_run_) side_.pop();
    if (cur_ == run_size_ && side_.empty() && size_ > 0) refill();
    select();
  }

  // Which tier holds the smallest entry.
  void select() {
    from_run_ = cur_ < run_size_ && (side_.empty() || earlier(run_[cur_], side_.top()));
  }

  // Makes the next non-empty bucket the sorted run, re-bucketing the overflow when the
  // buckets are used up. Precondition: the run is used up, the side heap is empty and
  // the queue is not.
  void refill() {
    for (;;) {
      while (cursor_ < bucket_count_) {
        std::vector<QueueEntry>& b = buckets_[cursor_];
        const bool loaded = !b.empty();
        if (loaded) load_run(b, horizon_);  // a bad_alloc there leaves the bucket as it was
        ++cursor_;
        horizon_ += std::uint64_t{1} << shift_;
        if (loaded) return;
      }
      rebucket();
    }
  }

  // Sorts bucket `b` (times in [start, start + 2^shift_)) into the run and empties it.
  void load_run(std::vector<QueueEntry>& b, std::uint64_t start) {
    const std::size_t n = b.size();
    if (n > run_capacity_) {
      const std::size_t capacity = std::max(n, 2 * run_capacity_);
      run_ = std::make_unique<QueueEntry[]>(capacity);
      run_capacity_ = capacity;
    }
    sort_into(b.data(), n, run_.get(), start, shift_);
    b.clear();
    cur_ = 0;
    run_size_ = n;
  }

  // Sorts the n entries of `in`, whose times lie in [start, start + 2^span_bits), into
  // `out`: a stable counting sort on the top bits of the time offset, then an insertion
  // sort, which has little left to do, for the exact order.
  void sort_into(const QueueEntry* in, std::size_t n, QueueEntry* out, std::uint64_t start,
                 unsigned span_bits) {
    if (n <= kSmallRun) {
      std::memcpy(out, in, n * sizeof(QueueEntry));
    } else {
      const unsigned want = std::min<unsigned>(
          static_cast<unsigned>(std::bit_width(n)) + kRadixExtraBits, kMaxRadixBits);
      const unsigned bits = std::min(want, span_bits);
      const unsigned drop = span_bits - bits;
      const std::size_t m = std::size_t{1} << bits;
      if (counts_.size() < m + 1) counts_.resize(m + 1);
      std::uint32_t* c = counts_.data();
      std::memset(c, 0, (m + 1) * sizeof(std::uint32_t));
      for (std::size_t i = 0; i < n; ++i) ++c[((in[i].time_ns - start) >> drop) + 1];
      bool crowded = false;
      for (std::size_t i = 1; i <= m; ++i) {
        crowded |= c[i] > kCrowded;
        c[i] += c[i - 1];
      }
      for (std::size_t i = 0; i < n; ++i) out[c[(in[i].time_ns - start) >> drop]++] = in[i];
      // c[i] is now the end of sub-bucket i. A crowded one (equal or near-equal times:
      // many priority ties, or a span far wider than its entries' spread) would cost
      // the insertion sort O(k^2): sort it properly unless it is in order already (the
      // common case of FIFO ties).
      std::size_t from = 0;
      for (std::size_t i = 0; crowded && i < m; ++i) {
        const std::size_t to = c[i];
        if (to - from > kCrowded && !std::is_sorted(out + from, out + to, Earlier{})) {
          std::sort(out + from, out + to, Earlier{});
        }
        from = to;
      }
    }
    for (std::size_t i = 1; i < n; ++i) {
      const QueueEntry x = out[i];
      const auto k = x.key();
      if (!(k < out[i - 1].key())) continue;
      std::size_t j = i;
      do {
        out[j] = out[j - 1];
        --j;
      } while (j > 0 && k < out[j - 1].key());
      out[j] = x;
    }
  }

  // Puts every entry back into the overflow and spreads it over new buckets. Called when
  // the side heap outgrows its share: the buckets were sized for another distribution
  // (typically the first entries of a run, pushed one by one with no pops between: the
  // first one alone sets the first bucket). Costs O(size) once per size/kSideFraction
  // entries pushed to the side heap, so O(1) amortised.
  void rebuild() {
    ++rebuilds_;
    gather_into_overflow();
    refill();
    select();
  }

  // Sorts the side heap's entries (sort_into over their own time span: O(k) unless
  // their times crowd, O(k log k) at worst) and merges them with the rest of the run into
  // a new run: O(r + k log k) for r entries left in the run and k in the side heap, with
  // r + k <= size / kMergeFraction and k > size / kSideFraction, so O(log k) a push
  // amortised.
  // Buckets and overflow keep their entries. Every allocation comes before the side heap
  // is drained: a bad_alloc leaves the queue as it was.
  void merge_side() {
    ++side_merges_;
    const std::size_t r = run_size_ - cur_;
    const std::size_t n = r + side_.size();
    const std::size_t k = side_.size();
    side_scratch_.reserve(k);
    if (k > sorted_capacity_) {
      const std::size_t capacity = std::max(k, 2 * sorted_capacity_);
      sorted_ = std::make_unique_for_overwrite<QueueEntry[]>(capacity);
      sorted_capacity_ = capacity;
    }
    if (counts_.size() < (std::size_t{1} << kMaxRadixBits) + 1)
      counts_.resize((std::size_t{1} << kMaxRadixBits) + 1);  // what sort_into may need
    if (n > spare_capacity_) {
      const std::size_t capacity = std::max(n, 2 * spare_capacity_);
      spare_ = std::make_unique<QueueEntry[]>(capacity);
      spare_capacity_ = capacity;
    }
    side_.drain_into(side_scratch_);
    // The side heap's entries by counting sort over their own time span (a thousand
    // receivers' deliveries of one packet lie within a sample tick or so).
    std::uint64_t lo = side_scratch_[0].time_ns, hi = lo;
    for (const QueueEntry& e : side_scratch_) {
      lo = std::min(lo, e.time_ns);
      hi = std::max(hi, e.time_ns);
    }
    QueueEntry* sorted = sorted_.get();
    sort_into(side_scratch_.data(), k, sorted, lo, static_cast<unsigned>(std::bit_width(hi - lo)));
    std::merge(run_.get() + cur_, run_.get() + run_size_, sorted, sorted + k, spare_.get(),
               Earlier{});
    side_scratch_.clear();
    std::swap(run_, spare_);
    std::swap(run_capacity_, spare_capacity_);
    cur_ = 0;
    run_size_ = n;
    select();
  }

  // Moves every entry into the overflow and forgets the buckets (the state of a queue
  // whose entries were all pushed before its first refill).
  void gather_into_overflow() {
    overflow_.reserve(size_);  // the inserts below cannot throw
    overflow_.insert(overflow_.end(), run_.get() + cur_, run_.get() + run_size_);
    cur_ = run_size_ = 0;
    side_.drain_into(overflow_);
    for (std::size_t b = cursor_; b < bucket_count_; ++b) {
      overflow_.insert(overflow_.end(), buckets_[b].begin(), buckets_[b].end());
      buckets_[b].clear();
    }
    cursor_ = bucket_count_ = 0;
    horizon_ = limit_ = 0;
  }

  // Spreads the overflow over new buckets sized from its own count and time span, and
  // from its median if the span is much wider than the bulk of the entries (a few far
  // events); entries beyond the last bucket stay in the overflow, in their order.
  // Precondition: the overflow is not empty, every bucket is used up.
  void rebucket() {
    std::uint64_t lo = ~std::uint64_t{0}, hi = 0;
    for (const QueueEntry& e : overflow_) {
      lo = std::min(lo, e.time_ns);
      hi = std::max(hi, e.time_ns);
    }
    const std::size_t count = overflow_.size();
    const std::size_t want = std::clamp<std::size_t>(count / kPerBucket, 1, kMaxBuckets);
    const std::uint64_t span = hi - lo + 1;
    shift_ = 0;
    while ((std::uint64_t{want} << shift_) < span) ++shift_;
    if (want >= 4) {
      // The median of an evenly spaced sample, and the width that puts about half the
      // entries into the first want / 2 buckets.
      std::uint64_t sample[kSample];
      const std::size_t k = std::min(count, kSample);
      for (std::size_t i = 0; i < k; ++i) sample[i] = overflow_[i * count / k].time_ns - lo;
      std::nth_element(sample, sample + k / 2, sample + k);
      const std::uint64_t median_width = sample[k / 2] / (want / 2) + 1;
      const unsigned median_shift = static_cast<unsigned>(std::bit_width(median_width - 1));
      shift_ = std::min(shift_, median_shift + kSkewBits);
    }
    const std::uint64_t covering = ((span - 1) >> shift_) + 1;
    bucket_count_ = static_cast<std::size_t>(std::min<std::uint64_t>(covering, 4 * want));
    if (buckets_.size() < bucket_count_) buckets_.resize(bucket_count_);
    base_ = horizon_ = lo;
    limit_ = lo + (std::uint64_t{bucket_count_} << shift_);
    cursor_ = 0;
    std::size_t kept = 0;
    for (const QueueEntry& e : overflow_) {
      if (e.time_ns < limit_) {
        buckets_[(e.time_ns - base_) >> shift_].push_back(e);
      } else {
        overflow_[kept++] = e;
      }
    }
    overflow_.resize(kept);
  }

  std::unique_ptr<QueueEntry[]> run_;  // the current bucket, sorted; [cur_, run_size_) remain
  std::size_t run_capacity_ = 0;
  std::unique_ptr<QueueEntry[]> spare_;  // merge_side()'s output, then swapped with run_
  std::size_t spare_capacity_ = 0;
  std::vector<QueueEntry> side_scratch_;
  std::unique_ptr<QueueEntry[]> sorted_;  // merge_side()'s sorted side heap
  std::size_t sorted_capacity_ = 0;
  std::uint64_t side_merges_ = 0, rebuilds_ = 0;
  std::size_t cur_ = 0;
  std::size_t run_size_ = 0;
  bool from_run_ = false;  // top() is run_[cur_] (else side_.top())
  QuadHeap side_;          // entries pushed before the horizon after their bucket was sorted
  std::vector<std::vector<QueueEntry>> buckets_;
  std::vector<QueueEntry> overflow_;
  std::vector<std::uint32_t> counts_;  // counting-sort scratch
  std::size_t size_ = 0;
  std::size_t cursor_ = 0;        // next bucket to sort into the run
  std::size_t bucket_count_ = 0;  // buckets in use
  unsigned shift_ = 0;            // bucket width = 2^shift_ ns
  std::uint64_t base_ = 0;        // start of bucket 0
  std::uint64_t horizon_ = 0;     // the run and side heap hold exactly the entries before this
  std::uint64_t limit_ = 0;       // end of the last bucket; later entries overflow
};

}  // namespace gremlins::des::detail
