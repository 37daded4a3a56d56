#pragma once
// What the data slicer hands the UART: the receiver's digital line as a run of equal
// cells (one cell per transmitted bit while a carrier is present, one noise cell per
// `noise_cell` otherwise). Times inside the PHY are int64 picoseconds ("ps") so that a
// 1/2400 s bit (416 666 666.67 ps, rounded once where derived) and a 16x UART sample
// tick keep sub-nanosecond phase; des::Time (ns) is converted at the kernel boundary.
//
// Invariants: cell_ps > 0; cell i covers [t0_ps + i cell_ps, t0_ps + (i+1) cell_ps);
// `before` is the line level just before t0_ps (the previous segment's last cell).
// A time exactly on a cell boundary belongs to the later cell. `words` has one more word
// after the one holding the last cell (a padding word: the UART reads 64 cells at a time).

#include <cstdint>

#include "des/time.hpp"

namespace gremlins::phy {

using Ps = std::int64_t;

constexpr Ps to_ps(des::Time t) {
  return t.count_ns() * 1000;
}
// Rounds up: an event derived from a PHY instant never runs before that instant.
constexpr des::Time ceil_time(Ps ps) {
  return des::Time::ns((ps + 999) / 1000);
}

struct LineSegment {
  Ps t0_ps = 0;
  Ps cell_ps = 1;
  const std::uint64_t* words = nullptr;
  std::int64_t cells = 0;
  bool before = true;
  double inv_cell = 1.0;

  static LineSegment make(Ps t0, Ps cell, const std::uint64_t* w, std::int64_t n, bool before) {
    return {t0, cell, w, n, before, 1.0 / static_cast<double>(cell)};
  }
  Ps end_ps() const { return t0_ps + cells * cell_ps; }
  // Cell containing t, for t0_ps <= t < end_ps().
  std::int64_t cell_at(Ps t) const {
    const Ps d = t - t0_ps;
    std::int64_t q = static_cast<std::int64_t>(static_cast<double>(d) * inv_cell);
    Ps r = d - q * cell_ps;
    while (r < 0) {
      --q;
      r += cell_ps;
    }
    while (r >= cell_ps) {
      ++q;
      r -= cell_ps;
    }
    return q;
  }
  bool level(std::int64_t cell) const {
    return cell < 0 ? before : ((words[cell >> 6] >> (cell & 63)) & 1u) != 0;
  }
  // Level at t; before t0_ps it is `before`, from end_ps() on the last cell's.
  bool level_at(Ps t) const {
    if (t < t0_ps) return before;
    if (t >= end_ps()) return cells > 0 ? level(cells - 1) : before;
    return level(cell_at(t));
  }
};

}  // namespace gremlins::phy
