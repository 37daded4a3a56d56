#include "phy/clean_decode.hpp"

#include <cassert>

namespace gremlins::phy {

bool next_clean_frame(const BitVector& cells, std::int64_t c, CleanFrame* next) {
  // The walk of Transceiver::decode_bytes: the hunt resumes inside cell c + 9, so the next
  // start bit is the next falling edge from cell c + 10 on.
  const auto n = static_cast<std::int64_t>(cells.size());
  const std::uint64_t* w = cells.words().data();
  const auto k = static_cast<std::int64_t>(detail::next_falling_edge(
      w, static_cast<std::size_t>(n), static_cast<std::size_t>(c + 10), true));
  if (k + 10 > n) return false;
  const auto i = static_cast<std::uint64_t>(k + 1);
  std::uint64_t v = w[i >> 6] >> (i & 63);
  if ((i & 63) > 55) v |= w[(i >> 6) + 1] << (64 - (i & 63));
  *next = {k, static_cast<std::uint8_t>(v), ((v >> 8) & 1u) == 0};
  return true;
}

CleanLock find_clean_som(const BitVector& cells, std::int64_t locked, const FramingParams& f) {
  CleanLock l;
  l.locked = locked;
  for (CleanFrame fr{locked, 0, false}; next_clean_frame(cells, fr.cell, &fr);) {
    if (!fr.framing_error && fr.value == f.som) {
      l.som_cell = fr.cell;
      break;
    }
    ++l.frames_before;
    l.errors_before += fr.framing_error ? 1 : 0;
  }
  return l;
}

CleanLock find_clean_som_in_bytes(std::span<const std::uint8_t> wire, std::int64_t locked,
                                  const FramingParams& f) {
  CleanLock l;
  l.locked = locked;
  for (auto j = static_cast<std::size_t>(locked / 10) + 1; j < wire.size(); ++j) {
    if (wire[j] == f.som) {
      l.som_cell = static_cast<std::int64_t>(10 * j);
      break;
    }
    ++l.frames_before;
  }
  return l;
}

namespace {
// The deframer's walk over a tail's frames from its SOM: the packets it completes, with
// its state after each, and its state at the end.
void feed_clean_tail(CleanTail& t, const FramingParams& f) {
  Deframer d(&f);
  d.push(f.som, false);
  for (std::size_t j = 1; j < t.frames.size(); ++j) {
    if (!d.push(t.frames[j].value, t.frames[j].framing_error)) continue;
    CleanTail::Completion c{static_cast<int>(j), DeframedPacket{}, d};
    d.packet_into(c.packet);
    t.completions.push_back(std::move(c));
  }
  t.end = d;
}
}  // namespace

void build_clean_tail_into(CleanTail& t, const BitVector& cells, std::int64_t som_cell,
                           const FramingParams& f) {
  t.som_cell = som_cell;
  t.frames.clear();
  t.errors_before.clear();
  t.completions.clear();
  t.frames.push_back({som_cell, f.som, false});
  t.errors_before.push_back(0);
  t.errors_before.push_back(0);
  for (CleanFrame next; next_clean_frame(cells, t.frames.back().cell, &next);) {
    t.frames.push_back(next);
    t.errors_before.push_back(t.errors_before.back() + (next.framing_error ? 1 : 0));
  }
  feed_clean_tail(t, f);
}

void build_clean_tail_from_bytes(CleanTail& t, std::span<const std::uint8_t> wire,
                                 std::int64_t som_cell, const FramingParams& f) {
  t.som_cell = som_cell;
  t.frames.clear();
  t.completions.clear();
  const auto first = static_cast<std::size_t>(som_cell / 10);
  assert(som_cell % 10 == 0 && first < wire.size() && wire[first] == f.som);
  for (std::size_t j = first; j < wire.size(); ++j)
    t.frames.push_back({static_cast<std::int64_t>(10 * j), wire[j], false});
  t.errors_before.assign(t.frames.size() + 1, 0);
  feed_clean_tail(t, f);
}

}  // namespace gremlins::phy
