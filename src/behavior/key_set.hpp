#pragma once
// A set of 64-bit keys with insert and clear only: open addressing, linear probing, a
// power-of-two table and Fibonacci hashing. It replaces std::unordered_set where the
// controller asks, at every update, whether each claim heard was counted already (the
// same answers as the node-based set, without its allocation and modulo per lookup).
// Iteration is not offered: nothing may depend on an order.

#include <array>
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

// KeySet for keys that belong to a peer (its id in the key's upper bits), with a small
// direct-mapped memory of the last key seen per peer slot (peer mod kSlots): the common
// case, a peer's claim unchanged since the last read, is answered there without probing
// the set. The same answers as KeySet alone; the memory stays small at any team size.
class PeerKeySet {
 public:
  bool insert(std::uint32_t peer, std::uint64_t k) {
    Last& l = last_[peer % kSlots];
    if (l.epoch == epoch_ && l.key == k) return false;
    l = {k, epoch_};
    return set_.insert(k);
  }
  // O(1) for the memory: entries of an older epoch count as empty.
  void clear() {
    set_.clear();
    ++epoch_;
  }

 private:
  static constexpr std::size_t kSlots = 128;
  struct Last {
    std::uint64_t key = 0;
    std::uint64_t epoch = 0;  // entries start in epoch 0, before the first (epoch 1)
  };
  KeySet set_;
  std::array<Last, kSlots> last_{};
  std::uint64_t epoch_ = 1;
};

}  // namespace gremlins::behavior
