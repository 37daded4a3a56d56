#pragma once
// A packed sequence of line cells (bit k = cell k, 1 = carrier on / UART mark), 64 per
// word, least significant bit first. Bits past size() in the last word are zero.

#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gremlins::phy {

class BitVector {
 public:
  BitVector() = default;
  explicit BitVector(std::size_t n) : words_((n + 63) / 64, 0), size_(n) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() {
    words_.clear();
    size_ = 0;
  }
  void resize_zero(std::size_t n) {
    words_.assign((n + 63) / 64 + 1, 0);
    size_ = n;
  }
  // n zero cells in exactly (n + 63) / 64 words (resize_zero adds a padding word).
  void assign_zero(std::size_t n) {
    words_.assign((n + 63) / 64, 0);
    size_ = n;
  }

  bool get(std::size_t i) const {
    assert(i < size_);
    return (words_[i >> 6] >> (i & 63)) & 1u;
  }
  void set(std::size_t i, bool v) {
    const std::uint64_t m = std::uint64_t{1} << (i & 63);
    words_[i >> 6] = v ? (words_[i >> 6] | m) : (words_[i >> 6] & ~m);
  }
  void push_back(bool v) {
    if ((size_ & 63) == 0 && words_.size() <= (size_ >> 6)) words_.push_back(0);
    if (v) words_[size_ >> 6] |= std::uint64_t{1} << (size_ & 63);
    ++size_;
  }
  // Appends the low n (<= 64) bits of v, least significant first.
  void append(std::uint64_t v, unsigned n) {
    if (n == 0) return;
    if (n < 64) v &= (std::uint64_t{1} << n) - 1;
    const std::size_t end = size_ + n;
    if (words_.size() < (end + 63) / 64) words_.resize((end + 63) / 64, 0);
    const unsigned s = size_ & 63;
    words_[size_ >> 6] |= v << s;
    if (s != 0 && s + n > 64) words_[(size_ >> 6) + 1] |= v >> (64 - s);
    size_ = end;
  }
  void reserve(std::size_t n) { words_.reserve((n + 63) / 64); }
  // Bits [i, i + n) as an integer (n <= 57), cell i in bit 0; cells past size() read 0.
  std::uint64_t extract(std::size_t i, unsigned n) const {
    const std::size_t w = i >> 6;
    const unsigned s = i & 63;
    std::uint64_t v = w < words_.size() ? words_[w] >> s : 0;
    if (s && w + 1 < words_.size()) v |= words_[w + 1] << (64 - s);
    return v & ((std::uint64_t{1} << n) - 1);
  }

  std::vector<std::uint64_t>& words() { return words_; }
  const std::vector<std::uint64_t>& words() const { return words_; }

 private:
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;
};

namespace detail {
// First k in [from, n) with cell k-1 == 1 and cell k == 0 (cell -1 reads as
// `before`), or n if there is none.
inline std::size_t next_falling_edge(const std::uint64_t* words, std::size_t n, std::size_t from,
                                     bool before) {
  if (from >= n) return n;
  std::size_t w = from >> 6;
  const std::size_t nw = (n + 63) >> 6;
  std::uint64_t carry = 0;
  if (w == 0) {
    carry = before ? 1u : 0u;
  } else {
    carry = words[w - 1] >> 63;
  }
  for (; w < nw; ++w) {
    const std::uint64_t cur = words[w];
    std::uint64_t e = ~cur & ((cur << 1) | carry);
    carry = cur >> 63;
    if (w == (from >> 6)) e &= ~std::uint64_t{0} << (from & 63);
    if (e) {
      const std::size_t k = (w << 6) + static_cast<std::size_t>(std::countr_zero(e));
      return k < n ? k : n;
    }
  }
  return n;
}
}  // namespace detail

}  // namespace gremlins::phy
