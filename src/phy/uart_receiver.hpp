#pragma once
// The ATmega8515 USART receiver in asynchronous normal mode (U2X = 0), 8N1, as its
// datasheet describes clock and data recovery (thesis appendix B relies on it):
// - The receiver samples the line 16 times per bit on its own clock (tick_ps, which
//   includes the clock offset). While idle it hunts for a high-to-low transition: the
//   first sample that reads 0 after a sample that read 1 is "sample 1" of a start bit.
// - Samples 8, 9 and 10 of every bit are majority-voted. A start bit whose vote is 1 is
//   rejected as a spike and the hunt resumes after its sample 10.
// - Data bits follow least significant first; the stop bit's vote 0 is a framing error
//   (the byte is still delivered, flagged). Either way the hunt for the next
//   high-to-low transition starts at the sample after the stop bit's sample 10, with
//   that sample as the "previous" one (so a stop bit read as 0 needs a 1 first).
// - On reset (receiver enabled) the previous sample is taken to be the line's current
//   level: a receiver switched on in the middle of a 0 does not see a start bit there.
// A byte is delivered at the time of its stop bit's sample 10 (when RXC would set).
//
// run() consumes a LineSegment up to `limit_ps` (exclusive, <= the segment's end) and
// suspends exactly there: no sample at or after limit_ps is taken, so a decode can be
// split at any instant and resumed with the next segment without changing the result.
// State is a small trivially copyable value (speculative decodes copy it).

#include <algorithm>
#include <bit>
#include <cstdint>

#include "phy/bit_vector.hpp"
#include "phy/line.hpp"

namespace gremlins::phy {

struct UartByte {
  std::uint8_t value = 0;
  bool framing_error = false;
  Ps time_ps = 0;   // stop bit's sample 10: when the byte is delivered
  Ps start_ps = 0;  // sample 1 of its start bit (the detected falling edge)
};

// Sample period of a receiver clock: bit time / 16, corrected by the offset in ppm
// (positive = fast clock = shorter ticks).
Ps uart_tick_ps(double bit_rate_bps, double clock_offset_ppm);

class UartReceiver {
 public:
  UartReceiver() = default;
  explicit UartReceiver(Ps tick_ps)
      : tick_(tick_ps), inv_tick_(1.0 / static_cast<double>(tick_ps)) {}

  // Enables the receiver at t_ps (its first sample tick) with the line at `level`.
  void reset(Ps t_ps, bool level) {
    phase_ = Phase::hunt;
    hunt_from_ = t_ps;
    tick0_ = t_ps;
    prev_ = level;
  }
  bool hunting() const { return phase_ == Phase::hunt; }
  Ps tick_ps() const { return tick_; }

  // Byte-level decoding of an error-free line (used by Transceiver when
  // UartParams::byte_decode is on). After a frame whose start bit was sample 1 at
  // frame_start, the next frame on a clean line of bit-time cells is detected at the
  // first tick of the grid frame_start + Z tick_ps at or after the next falling edge B;
  // it is read correctly whatever that offset in [0, tick) is iff every vote sample of
  // every bit stays inside its cell (aligned_frames_exact).
  // frame_start_after(frame_start, B): the next frame's sample 1; byte_time(start): its
  // delivery instant (stop bit's sample 10).
  Ps frame_start_after(Ps frame_start, Ps boundary) const {
    const Ps d = boundary - frame_start;
    return frame_start + (d + tick_ - 1) / tick_ * tick_;
  }
  Ps byte_time(Ps frame_start) const { return frame_start + kSpan * tick_; }
  // True iff, for every offset r in [0, tick) of sample 1 after a cell boundary, the
  // three votes of each of the 10 bits fall inside that bit's cell of length cell_ps and
  // the hunt after the stop bit resumes inside the stop cell (so it sees the next start
  // edge). Holds for |clock offset| up to about 2 %.
  bool aligned_frames_exact(Ps cell_ps) const {
    for (Ps i = 0; i < 10; ++i)
      if ((16 * i + 7) * tick_ < i * cell_ps ||
          (tick_ - 1) + (16 * i + 9) * tick_ >= (i + 1) * cell_ps)
        return false;
    return (kSpan + 1) * tick_ >= 9 * cell_ps && (tick_ - 1) + (kSpan + 1) * tick_ < 10 * cell_ps;
  }
  // Puts the receiver in the state it is in after such a frame: hunting from the sample
  // after the stop bit's sample 10, previous sample = that sample (stop_level), tick grid
  // anchored at frame_start.
  void resume_after_frame(Ps frame_start, bool stop_level) {
    phase_ = Phase::hunt;
    start_ = frame_start;
    tick0_ = frame_start;
    hunt_from_ = frame_start + (kSpan + 1) * tick_;
    prev_ = stop_level;
  }

  // Earliest instant at which the k-th byte (k >= 1) from now can be delivered, whatever
  // the line does: the current frame's stop bit (or, hunting, a start bit at the next
  // sample) gives the first, and each further frame takes at least kSpan + 1 ticks (its
  // hunt starts one tick after the previous stop bit's sample 10). A rejected start bit
  // only delays bytes, so this is a lower bound.
  Ps earliest_byte_ps(int k) const {
    const Ps first = (phase_ == Phase::frame ? start_ : hunt_from_) + kSpan * tick_;
    return first + static_cast<Ps>(k - 1) * (kSpan + 1) * tick_;
  }

  // Decodes seg up to limit_ps; sink(const UartByte&) returns true to stop after that
  // byte. Returns true if stopped by the sink.
  template <class Sink>
  bool run(const LineSegment& seg, Ps limit_ps, Sink&& sink);

 private:
  enum class Phase : std::uint8_t { hunt, frame };
  static constexpr int kSpan = 16 * 9 + 9;  // sample 1 of start bit -> sample 10 of stop

  // First sample tick at or after t.
  Ps ceil_tick(Ps t) const {
    const Ps d = t - tick0_;
    auto n = static_cast<std::int64_t>(static_cast<double>(d) * inv_tick_);
    while (n * tick_ < d) ++n;
    while ((n - 1) * tick_ >= d) --n;
    return tick0_ + n * tick_;
  }
  // The 64 cells from cell c (c < seg.cells) as an integer, cell c in bit 0; cells past
  // the segment's end read whatever its words hold there (the segment's padding word
  // after its last one makes the read valid).
  static std::uint64_t cells_from(const LineSegment& seg, std::int64_t c) {
    const auto i = static_cast<std::size_t>(c);
    const unsigned s = i & 63;
    return (seg.words[i >> 6] >> s) | ((seg.words[(i >> 6) + 1] << 1) << (63 - s));
  }
  // Ticks to cover d >= 0: ceil(d / tick_).
  std::int64_t ticks_to(Ps d) const { return (d + tick_ - 1) / tick_; }
  Ps sample_time(int bit, int j) const { return start_ + (16 * bit + 7 + j) * tick_; }
  void begin_frame(Ps start) {
    phase_ = Phase::frame;
    start_ = start;
    tick0_ = start;
    bit_ = 0;
    j_ = 0;
    lows_ = 0;
    data_ = 0;
  }
  void end_frame(Ps last_sample, bool level) {
    phase_ = Phase::hunt;
    hunt_from_ = last_sample + tick_;
    prev_ = level;
  }

  // What read_bits did: the frame goes on (from bit_), it ended (a spike or the stop
  // bit), or the sink asked to stop.
  enum class Read : std::uint8_t { more, ended, stopped };
  // From bit_ on (j_ == 0): the bits whose three votes come before the limit inside the
  // segment, each bit's votes in one cell and the cells consecutive, read at once from
  // the segment's words, with what the slow path would do bit by bit (a start bit voted 1
  // is a spike; the stop bit ends the frame and goes to the sink). Fewer than two such
  // bits: nothing (the slow path reads them as fast).
  template <class Sink>
  Read read_bits(const LineSegment& seg, Ps limit_ps, Sink& sink) {
    const int b = bit_;
    const Ps tb = sample_time(b, 0);
    if (tb < seg.t0_ps) return Read::more;
    const Ps end = std::min(limit_ps, seg.end_ps());
    int m = 9;  // the last bit whose third vote comes before end
    while (m > b && sample_time(m, 2) >= end) --m;
    if (m <= b) return Read::more;
    const std::int64_t c = seg.cell_at(tb);
    // Vote offsets into the cells are linear in the bit index: the first and the last
    // bit's inside their cells means all are.
    const Ps r = tb - seg.t0_ps - c * seg.cell_ps;
    const Ps rm = r + static_cast<Ps>(m - b) * (16 * tick_ - seg.cell_ps);
    const Ps room = seg.cell_ps - 2 * tick_;
    if (!(r < room && rm >= 0 && rm < room)) return Read::more;
    const std::uint64_t v = cells_from(seg, c);  // bit j of the frame at bit j - b
    if (b == 0 && (v & 1u)) {                    // start bit voted 1: a spike
      end_frame(sample_time(0, 2), true);
      return Read::ended;
    }
    const int lo = std::max(b, 1), hi = std::min(m, 8);  // data bits lo..hi
    if (lo <= hi)
      data_ = static_cast<std::uint16_t>(
          data_ | (((v >> (lo - b)) & ((1u << (hi - lo + 1)) - 1)) << (lo - 1)));
    if (m < 9) {
      bit_ = static_cast<std::uint8_t>(m + 1);
      return Read::more;
    }
    const bool stop = ((v >> (9 - b)) & 1u) != 0;
    const Ps ts = sample_time(9, 2);
    end_frame(ts, stop);
    return sink(UartByte{static_cast<std::uint8_t>(data_), !stop, ts, start_}) ? Read::stopped
                                                                               : Read::ended;
  }

  Ps tick_ = 26'041'667;
  double inv_tick_ = 1.0 / 26'041'667;
  Phase phase_ = Phase::hunt;
  bool prev_ = true;
  std::uint8_t bit_ = 0, j_ = 0, lows_ = 0;
  std::uint16_t data_ = 0;
  Ps hunt_from_ = 0;
  Ps tick0_ = 0;
  Ps start_ = 0;
};

template <class Sink>
bool UartReceiver::run(const LineSegment& seg, Ps limit_ps, Sink&& sink) {
  for (;;) {
    if (phase_ == Phase::hunt) {
      const Ps h = hunt_from_;
      if (h >= limit_ps) return false;
      Ps start = 0;
      const std::int64_t c = h < seg.t0_ps ? -1 : seg.cell_at(h);
      const bool lv = seg.level(c);
      if (prev_ && !lv) {
        start = h;
      } else {
        const auto k = static_cast<std::int64_t>(
            detail::next_falling_edge(seg.words, static_cast<std::size_t>(seg.cells),
                                      static_cast<std::size_t>(c + 1), seg.before));
        const Ps boundary = k < seg.cells ? seg.t0_ps + k * seg.cell_ps : seg.end_ps();
        const Ps tau = ceil_tick(boundary);
        if (k >= seg.cells || tau >= limit_ps) {
          hunt_from_ = ceil_tick(limit_ps);
          prev_ = seg.level_at(hunt_from_ - tick_);
          return false;
        }
        start = tau;
      }
      begin_frame(start);
    }
    // Fast path: the whole frame lies before the limit inside this segment and each
    // bit's three votes fall in one cell, cells consecutive: read the 10 cells at once.
    // Frames that follow back to back (stop bit 1, next cell 0: the falling edge is the
    // cell boundary) are chained without recomputing cell indices.
    if (bit_ == 0 && j_ == 0 && start_ + 7 * tick_ >= seg.t0_ps &&
        start_ + kSpan * tick_ < limit_ps) {
      const Ps t07 = sample_time(0, 0);
      std::int64_t c = seg.cell_at(t07);
      // Offset of the start bit's sample 8 into its cell; the frame's votes stay inside
      // cells c .. c + 9 iff both the first and the last bit's three samples do
      // (sample positions are linear in the bit index).
      Ps r0 = t07 - seg.t0_ps - c * seg.cell_ps;
      const Ps room = seg.cell_ps - 2 * tick_;
      const Ps ten = 10 * seg.cell_ps;
      bool chained = true;
      while (chained) {
        chained = false;
        const Ps r9 = r0 + 144 * tick_ - 9 * seg.cell_ps;
        if (!(r0 < room && r9 >= 0 && r9 < room)) break;
        const std::uint64_t v = cells_from(seg, c);
        if (v & 1u) {  // start bit voted 1: a spike
          end_frame(sample_time(0, 2), true);
          break;
        }
        const bool stop = (v >> 9) & 1u;
        const Ps t = sample_time(9, 2);
        end_frame(t, stop);
        if (sink(UartByte{static_cast<std::uint8_t>(v >> 1), !stop, t, start_})) return true;
        const std::int64_t cn = c + 10;
        if (cn >= seg.cells) break;
        // The hunt resumes at sample 155 (in cell c + 9 or c + 10) with the stop bit's
        // level as the previous sample: a start bit there if the stop bit read 1 and cell
        // cn reads 0 (back to back), else the next falling edge from cell cn + 1 on (an
        // edge at cn needs a 1 in the stop cell and a 0 in cn). That is the first cell
        // k >= cn reading 0 after a 1, the stop cell counting as the cell before cn; the
        // frame starts at the first tick at or after its boundary. The 64 cells from the
        // stop cell are searched at once, without a branch on the cells (the line here is
        // mostly noise: random cells, random branches).
        const std::uint64_t u = cells_from(seg, cn - 1);  // bit 0: the stop cell
        const std::uint64_t e = ~u & (u << 1);            // bit b: a falling edge at cn - 1 + b
        const std::int64_t k = e != 0 ? cn - 1 + std::countr_zero(e)
                                      : static_cast<std::int64_t>(detail::next_falling_edge(
                                            seg.words, static_cast<std::size_t>(seg.cells),
                                            static_cast<std::size_t>(cn + 63), seg.before));
        if (k >= seg.cells) break;
        const std::int64_t n = ticks_to(ten - (r0 - 7 * tick_) + (k - cn) * seg.cell_ps);
        const Ps ns = start_ + n * tick_;
        if (ns + kSpan * tick_ >= limit_ps) break;
        begin_frame(ns);
        r0 += n * tick_ - ten - (k - cn) * seg.cell_ps;
        c = k;
        chained = true;
      }
      if (phase_ == Phase::hunt) continue;
    }
    // Slow path: one bit at a time, with one cell lookup when its three vote samples lie
    // in one cell of the segment (the cell following the previous bit's, usually), else
    // one vote sample at a time. First (once, at a bit's start) the bits read at once that
    // can be (read_bits: a frame cut by the limit, or resumed in a new segment).
    std::int64_t cell = -1;
    bool at_once = true;
    for (;;) {
      if (at_once && j_ == 0) {
        at_once = false;
        const Read r = read_bits(seg, limit_ps, sink);
        if (r == Read::stopped) return true;
        if (r == Read::ended) break;
        cell = -1;
      }
      Ps ts = sample_time(bit_, j_);
      if (ts >= limit_ps) return false;
      bool lv;
      const Ps t2 = ts + 2 * tick_;
      if (j_ == 0 && ts >= seg.t0_ps && t2 < limit_ps && t2 < seg.end_ps()) {
        if (cell < 0) {
          cell = seg.cell_at(ts);
        } else {
          while (ts >= seg.t0_ps + (cell + 1) * seg.cell_ps) ++cell;
        }
        if (t2 < seg.t0_ps + (cell + 1) * seg.cell_ps) {
          lv = seg.level(cell);
          lows_ = lv ? 0 : 3;
          j_ = 3;
          ts = t2;
        } else {
          lv = seg.level(cell);
          lows_ = static_cast<std::uint8_t>(lows_ + (lv ? 0 : 1));
          ++j_;
          continue;
        }
      } else {
        lv = seg.level_at(ts);
        lows_ = static_cast<std::uint8_t>(lows_ + (lv ? 0 : 1));
        if (++j_ < 3) continue;
      }
      const bool v = lows_ < 2;
      j_ = 0;
      lows_ = 0;
      if (bit_ == 0) {
        if (v) {
          end_frame(ts, lv);
          break;
        }
      } else if (bit_ <= 8) {
        data_ = static_cast<std::uint16_t>(data_ | (v ? 1u << (bit_ - 1) : 0u));
      } else {
        end_frame(ts, lv);
        if (sink(UartByte{static_cast<std::uint8_t>(data_), !v, ts, start_})) return true;
        break;
      }
      ++bit_;
    }
  }
}

}  // namespace gremlins::phy
