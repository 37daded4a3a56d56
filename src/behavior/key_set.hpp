#pragma once
// A set of 64-bit keys with insert and clear only: open addressing, linear probing, a
// power-of-two table and Fibonacci hashing. It replaces std::unordered_set where the
// controller asks, at every update, whether each claim heard was counted already (the
// same answers as the node-based set, without its allocation and modulo per lookup).
// Iteration is not offered: nothing may depend on an order.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gremlins::behavior {

class KeySet {
 public:
  // Adds `k`; true if it was not in the set.
  bool insert(std::uint64_t k) {
    if ((size_ + 1) * 4 > slots_.size() * 3) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = index(k, mask);; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (!s.used) {
        s = {k, true};
        ++size_;
        return true;
      }
      if (s.key == k) return false;
    }
  }
  bool contains(std::uint64_t k) const {
    if (size_ == 0) return false;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = index(k, mask);; i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (!s.used) return false;
      if (s.key == k) return true;
    }
  }
  void clear() {
    if (size_ == 0) return;
    for (auto& s : slots_) s.used = false;
    size_ = 0;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    bool used = false;
  };
  static std::size_t index(std::uint64_t k, std::size_t mask) {
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> 32) & mask;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 16 : old.size() * 2, Slot{});
    size_ = 0;
    for (const auto& s : old)
      if (s.used) insert(s.key);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

// KeySet for keys that belong to a peer (its id in the key's upper bits): remembers each
// peer's last key, so the common case (the peer's claim unchanged since the last read)
// answers from a flat array without probing the set. The same answers as KeySet alone.
class PeerKeySet {
 public:
  bool insert(std::uint32_t peer, std::uint64_t k) {
    if (peer < last_.size() && last_[peer] == k) return false;
    if (peer >= last_.size()) last_.resize(peer + std::size_t{1}, kNone);
    last_[peer] = k;
    return set_.insert(k);
  }
  void clear() {
    set_.clear();
    last_.assign(last_.size(), kNone);
  }

 private:
  static constexpr std::uint64_t kNone = ~std::uint64_t{0};  // no reset key is all ones
  KeySet set_;
  std::vector<std::uint64_t> last_;  // index = peer id
};

}  // namespace gremlins::behavior
