#include "phy/sync_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "phy/data_slicer.hpp"
#include "phy/uart_receiver.hpp"

namespace gremlins::phy {

SyncLine make_sync_line(const FramingParams& f, std::span<const std::uint8_t> data,
                        double bit_rate_bps, double clock_offset_ppm) {
  SyncLine l;
  l.wire = encode_packet(f, 1, data);
  l.som = som_index(f);
  l.sync_begin = f.preamble_len;
  l.sync_len = static_cast<int>(f.sync.size());
  l.cell_ps = static_cast<Ps>(std::llround(1e12 / bit_rate_bps));
  l.tick_ps = uart_tick_ps(bit_rate_bps, clock_offset_ppm);
  return l;
}

WakeResult decode_from_wake(const SyncLine& line, Ps wake_ps) {
  BitVector cells = uart_line_bits(line.wire);
  cells.words().push_back(0);
  const LineSegment seg = LineSegment::make(0, line.cell_ps, cells.words().data(),
                                            static_cast<std::int64_t>(cells.size()), true);
  UartReceiver uart(line.tick_ps);
  uart.reset(wake_ps, seg.level_at(wake_ps));
  WakeResult r;
  r.wake_ps = wake_ps;
  const Ps som_start = static_cast<Ps>(line.som) * 10 * line.cell_ps;
  uart.run(seg, seg.end_ps(), [&](const UartByte& b) {
    if (r.state < 0) r.state = static_cast<int>((b.start_ps / line.cell_ps) % 10);
    r.bytes.push_back(b.value);
    r.start_cells.push_back(static_cast<int>(b.start_ps / line.cell_ps));
    if (b.framing_error) {
      ++r.framing_errors;
      const auto frame = static_cast<int>(b.time_ps / (10 * line.cell_ps));
      if (frame >= line.sync_begin && frame < line.sync_begin + line.sync_len)
        r.fe_in_sync_byte.push_back(frame - line.sync_begin + 1);
    }
    if (!b.framing_error && b.start_ps >= som_start && b.start_ps <= som_start + line.tick_ps)
      r.aligned = true;
    return false;
  });
  return r;
}

Ps state_wake_ps(const SyncLine& line, int k) {
  return k == 0 ? -line.cell_ps / 2 : (k - 1) * line.cell_ps + line.cell_ps / 2;
}

bool aligns_all_states(const SyncLine& line) {
  for (int k = 0; k <= 8; k += 2)
    if (!decode_from_wake(line, state_wake_ps(line, k)).aligned) return false;
  return true;
}

RcSyncQuality rc_sync_quality(const SyncLine& line, const SlicerParams& slicer, double sigma) {
  const BitVector cells = uart_line_bits(line.wire);
  const auto k = SlicerCoefficients::make(static_cast<double>(line.cell_ps) * 1e-12,
                                          slicer.time_constant_s, slicer.rc);
  const SlicerTrack t = make_slicer_track(cells, 0, 0.0, k);
  const ErrorTable e(sigma);
  RcSyncQuality q;
  double log_ok = 0;
  int qmin = 255;
  for (int c = line.sync_begin * 10; c < (line.som + 1) * 10; ++c) {
    const std::uint8_t qc = t.q(c);
    qmin = std::min<int>(qmin, qc);
    log_ok += std::log1p(-e.p(qc));
  }
  q.p_all_correct = std::exp(log_ok);
  q.min_margin = qmin / 256.0;
  return q;
}

}  // namespace gremlins::phy
