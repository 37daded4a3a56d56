#include "phy/transceiver.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <string>

#include "phy/noise.hpp"
#include "phy/path_loss.hpp"
#include "phy/priorities.hpp"

namespace gremlins::phy {

namespace {
// Noise is decoded ahead in growing windows (64, 128, ... 4096 cells) so that a short
// gap between carriers costs little and a long idle period few events.
constexpr std::int64_t kNoiseCellsMin = 64;
constexpr std::int64_t kNoiseCellsMax = 4096;
}  // namespace

Transceiver::Transceiver(Channel& ch, int id, Position at)
    : ch_(ch),
      sim_(ch.sim()),
      id_(id),
      pos_(at),
      noise_key_(ch.streams().key("phy/noise/rx/" + std::to_string(id))),
      byte_decode_(ch.params().uart.byte_decode),
      chain_decode_(false),
      committed_{UartReceiver(uart_tick_ps(ch.params().radio.bit_rate_bps,
                                           ch.params().uart.clock_offset_ppm)),
                 0, 0, ReceiverStats{}, Deframer(&ch.params().framing)},
      ahead_(committed_),
      clock_rng_(ch.streams().stream("phy/uart/rx/" + std::to_string(id))) {
  byte_decode_ = byte_decode_ && committed_.uart.aligned_frames_exact(ch.bit_ps());
  chain_decode_ = byte_decode_ && ch.params().uart.acquire_shortcut;
}

double Transceiver::power_from(Position from) {
  if (from.x_m != memo_from_.x_m || from.y_m != memo_from_.y_m || pos_.x_m != memo_at_.x_m ||
      pos_.y_m != memo_at_.y_m) {
    memo_from_ = from;
    memo_at_ = pos_;
    memo_p_ = received_power_dbm(ch_.params().radio, distance_m(pos_, from));
  }
  return memo_p_;
}

void Transceiver::power_on() {
  if (state_ != RadioState::off) return;
  state_ = RadioState::starting;
  radio_event_ = sim_.schedule(des::Time::from_seconds(ch_.params().radio.rx_turn_on_s),
                               priority::radio, [this] { enter_rx(); });
}

void Transceiver::power_off() {
  if (state_ == RadioState::rx) leave_rx();
  sim_.cancel(radio_event_);
  queue_.clear();
  state_ = RadioState::off;
}

void Transceiver::send(std::span<const std::uint8_t> data) {
  send_wire(encode_packet(ch_.params().framing, address(), data));
}

void Transceiver::send_wire(std::vector<std::uint8_t> bytes) {
  if (state_ == RadioState::off) return;  // a switched-off radio sends nothing, later either
  queue_.push_back(std::move(bytes));
  if (state_ == RadioState::rx) {
    leave_rx();
    state_ = RadioState::turnaround;
    radio_event_ = sim_.schedule(des::Time::from_seconds(ch_.params().radio.turnaround_s),
                                 priority::radio, [this] { start_next_tx(); });
  }
}

void Transceiver::start_next_tx() {
  state_ = RadioState::tx;
  std::vector<std::uint8_t> bytes = std::move(queue_.front());
  queue_.pop_front();
  ch_.start_transmission(*this, bytes);
}

void Transceiver::transmission_done() {
  if (state_ != RadioState::tx) return;  // switched off while on the air: stays off
  if (on_sent_) on_sent_();
  if (!queue_.empty()) {
    start_next_tx();
    return;
  }
  state_ = RadioState::turnaround;
  radio_event_ = sim_.schedule(des::Time::from_seconds(ch_.params().radio.turnaround_s),
                               priority::radio, [this] { enter_rx(); });
}

void Transceiver::carrier_start(Transmission& tx, double p_dbm) {
  if (listening()) commit_to(to_ps(sim_.now()));
  const double theta = listening() ? theta_at(to_ps(sim_.now())) : 0;
  active_.push_back({&tx, p_dbm});
  if (listening()) {
    build_piece(to_ps(sim_.now()), theta);
    speculate();
  }
}

void Transceiver::carrier_stop(Transmission& tx) {
  if (listening()) commit_to(to_ps(sim_.now()));
  const double theta = listening() ? theta_at(to_ps(sim_.now())) : 0;
  active_.erase(
      std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.tx == &tx; }));
  carrier_seen_ = true;
  carrier_end_ = sim_.now();
  if (listening()) {
    build_piece(to_ps(sim_.now()), theta);
    speculate();
  } else if (piece_.tx == &tx) {
    piece_.tx = nullptr;
    piece_.track = nullptr;
  }
}

bool Transceiver::lone_arrival_theta(double* theta) const {
  if (!listening() || !active_.empty() || !ch_.params().slicer.rc) return false;
  *theta = theta_at(to_ps(sim_.now()));
  return true;
}

void Transceiver::enter_rx() {
  state_ = RadioState::rx;
  const Ps t = to_ps(sim_.now());
  build_piece(t, 0.0);
  const Ps phase =
      static_cast<Ps>(clock_rng_() % static_cast<std::uint64_t>(committed_.uart.tick_ps()));
  committed_.uart.reset(t + phase, piece_.seg.level_at(t + phase));
  committed_.deframer.reset();
  committed_.t = t;
  ahead_valid_ = false;
  speculate();
  if (!queue_.empty()) {
    leave_rx();
    state_ = RadioState::turnaround;
    radio_event_ = sim_.schedule(des::Time::from_seconds(ch_.params().radio.turnaround_s),
                                 priority::radio, [this] { start_next_tx(); });
  }
}

void Transceiver::leave_rx() {
  commit_to(to_ps(sim_.now()));
  state_ = RadioState::off;
  piece_.tx = nullptr;
  piece_.track = nullptr;
}

double Transceiver::theta_at(Ps t) const {
  if (!ch_.params().slicer.rc) return 0.5;
  if (piece_.kind == PieceKind::carrier && piece_.track) {
    const SlicerTrack& tr = *piece_.track;
    const std::int64_t c = std::clamp(piece_.tx->cell_of(t), tr.start_cell, tr.end_cell());
    return tr.theta_at(c);
  }
  if (ch_.params().slicer.time_constant_s <= 0) return 0;
  return theta_start_ * ch_.relaxation(t - piece_.start_ps);
}

void Transceiver::build_piece(Ps t, double theta) {
  const bool before = piece_.seg.words ? piece_.seg.level_at(t - 1) : true;
  theta_start_ = theta;
  if (active_.empty()) {
    noise_started_ = false;
    build_noise(t, t, detail::piece_key(noise_key_, ++piece_serial_), before);
    piece_.start_ps = t;
    return;
  }
  const RadioParams& r = ch_.params().radio;
  // Dominant: earliest start (then lowest serial); strongest decides capture and noise.
  const Active* dom = &active_.front();
  const Active* strong = &active_.front();
  for (const Active& a : active_) {
    if (a.tx->start_ps < dom->tx->start_ps ||
        (a.tx->start_ps == dom->tx->start_ps && a.tx->serial < dom->tx->serial))
      dom = &a;
    if (a.p_dbm > strong->p_dbm) strong = &a;
  }
  bool single = active_.size() == 1;
  if (!single && r.capture_threshold_db > 0) {
    bool captures = true;
    for (const Active& a : active_)
      if (&a != strong && strong->p_dbm - a.p_dbm < r.capture_threshold_db) captures = false;
    if (captures) {
      single = true;
      dom = strong;
    }
  }
  Transmission& x = *dom->tx;
  const std::int64_t n = static_cast<std::int64_t>(x.cells.size());
  const std::int64_t s = std::clamp<std::int64_t>(x.cell_of(t), 0, n - 1);
  const SlicerTrack* track = nullptr;
  const std::uint64_t* src = x.cells.words().data();
  if (single) {
    track = &x.track(s, theta, ch_.slicer_carrier());
  } else {
    private_clean_.resize_zero(static_cast<std::size_t>(n));
    for (std::int64_t c = s; c < n; ++c) {
      const Ps centre = x.start_ps + c * x.cell_ps + x.cell_ps / 2;
      bool v = false;
      for (const Active& a : active_) v = v || a.tx->carrier_at(centre);
      private_clean_.set(static_cast<std::size_t>(c), v);
    }
    fill_slicer_track(private_track_, private_clean_, s, theta, ch_.slicer_carrier());
    track = &private_track_;
    src = private_clean_.words().data();
  }
  const std::int64_t w0 = s >> 6;
  const std::int64_t nw = (n + 63) / 64 - w0;
  buf_.assign(src + w0, src + w0 + nw);
  buf_.push_back(0);
  if (!memo_table_ || memo_table_p_ != strong->p_dbm ||
      memo_table_gen_ != ch_.error_table_generation()) {
    memo_table_ = &ch_.error_table(strong->p_dbm);
    memo_table_p_ = strong->p_dbm;
    memo_table_gen_ = ch_.error_table_generation();
  }
  const ErrorTable& table = *memo_table_;
  const std::uint64_t key = detail::piece_key(noise_key_, ++piece_serial_);
  if (ch_.params().slicer.packet_error_draws) {
    table.apply_packet(buf_.data(), w0, *track, s, n, key);
  } else {
    table.apply(buf_.data(), w0, *track, s, n, key);
  }
  piece_.clean_from = kNoClean;
  if (single && byte_decode_) {
    // The first cell after the last flipped one (cells before s are never read).
    piece_.clean_from = s;
    for (std::int64_t i = nw - 1; i >= 0; --i) {
      const std::uint64_t d = buf_[static_cast<std::size_t>(i)] ^ src[w0 + i];
      if (d) {
        piece_.clean_from = std::max(s, (w0 + i) * 64 + 64 - std::countl_zero(d));
        break;
      }
    }
  }
  piece_.kind = PieceKind::carrier;
  piece_.tx = &x;
  piece_.track = track;
  piece_.base_cell = w0 * 64;
  piece_.start_ps = t;
  piece_.seg = LineSegment::make(x.start_ps + w0 * 64 * x.cell_ps, x.cell_ps, buf_.data(),
                                 n - w0 * 64, before);
  Ps end = x.end_ps();
  for (const Active& a : active_) end = std::min(end, a.tx->end_ps());
  piece_.limit_ps = to_ps(ceil_time(end));
}

void Transceiver::build_noise(Ps t, Ps run_t0, std::uint64_t run_key, bool before) {
  const Ps cell = ch_.noise_cell_ps();
  const std::int64_t w0 = ((t - run_t0) / cell) >> 6;
  const std::int64_t cells =
      t == run_t0 ? kNoiseCellsMin : std::min(kNoiseCellsMax, 2 * piece_.seg.cells);
  const std::int64_t nw = cells / 64;
  buf_.resize(static_cast<std::size_t>(nw + 1));
  for (std::int64_t i = 0; i < nw; ++i)
    buf_[static_cast<std::size_t>(i)] = detail::draw(run_key, static_cast<std::uint64_t>(w0 + i));
  buf_[static_cast<std::size_t>(nw)] = 0;
  piece_.kind = PieceKind::noise;
  piece_.clean_from = kNoClean;
  piece_.tx = nullptr;
  piece_.track = nullptr;
  piece_.run_t0 = run_t0;
  piece_.run_key = run_key;
  piece_.seg = LineSegment::make(run_t0 + w0 * 64 * cell, cell, buf_.data(), cells, before);
  piece_.limit_ps = piece_.seg.end_ps() / 1000 * 1000;
}

void Transceiver::commit_to(Ps t) {
  sim_.cancel(pending_);
  lazy_ = false;
  if (ahead_valid_ && ahead_.t == t && !ahead_has_packet_) {
    committed_ = ahead_;
  } else {
    if (ahead_valid_ && committed_.t < t) ++committed_.stats.redecodes;
    decode(committed_, t, false, nullptr);
  }
  ahead_valid_ = false;
}

Ps Transceiver::packet_horizon_ps(const RxState& s) const {
  return s.uart.earliest_byte_ps(s.deframer.bytes_to_complete());
}

void Transceiver::speculate() {
  if (piece_.kind == PieceKind::noise) {
    // No packet can complete before the horizon: decoding ahead would be wasted whenever
    // a carrier starts first (the usual case: the gaps between slots). Decode lazily,
    // either at the carrier's start (commit_to) or at a checkpoint at the horizon: when
    // the horizon covers the window, or in the first window after a carrier (long idle
    // stretches keep the growing windows and their few events).
    const Ps h = std::min(packet_horizon_ps(committed_), piece_.seg.end_ps()) / 1000 * 1000;
    const bool first = piece_.start_ps == piece_.run_t0;
    if (h > committed_.t && h > to_ps(sim_.now()) && (first || h >= piece_.limit_ps)) {
      piece_.limit_ps = std::min(piece_.limit_ps, h);
      ahead_valid_ = false;
      lazy_ = true;
      pending_ = sim_.schedule_parked(ch_.checkpoint_park(), ceil_time(piece_.limit_ps),
                                      priority::radio, [this] { on_event(); });
      return;
    }
  }
  if (piece_.kind == PieceKind::noise && !noise_started_) {
    // Decode noise only once nothing else happens at this instant (a carrier starting
    // at the same time, back to back, would discard the work at once).
    noise_started_ = true;
    pending_ = sim_.schedule_at(sim_.now(), priority::radio, [this] {
      pending_ = {};
      speculate();
    });
    return;
  }
  ahead_ = committed_;
  ahead_has_packet_ = decode(ahead_, piece_.limit_ps, true, &ahead_packet_);
  ahead_valid_ = true;
  if (ahead_has_packet_) {
    pending_ = sim_.schedule_at(ceil_time(ahead_.last_byte_ps), priority::delivery,
                                [this] { on_event(); });
  } else if (piece_.kind == PieceKind::noise) {
    pending_ =
        sim_.schedule_at(ceil_time(piece_.limit_ps), priority::radio, [this] { on_event(); });
  }
}

bool Transceiver::packet_done(RxState& s, Ps time_ps, bool stop_at_packet, DeframedPacket* out) {
  ++s.stats.packets;
  s.last_byte_ps = time_ps;
  DeframedPacket& p = stop_at_packet ? *out : scratch_;
  s.deframer.packet_into(p);
  if (p.corrupt) ++s.stats.corrupt_packets;
  if (stop_at_packet) return true;
  deliver(p, ceil_time(time_ps));
  return false;
}

bool Transceiver::decode(RxState& s, Ps limit, bool stop_at_packet, DeframedPacket* out) {
  const Ps lim = std::min(limit, piece_.seg.end_ps());
  bool stopped = false;
  const Transmission* x =
      piece_.kind == PieceKind::carrier && piece_.clean_from != kNoClean ? piece_.tx : nullptr;
  while (s.t < lim) {
    std::int64_t locked = -1;
    Ps frame_start = 0;
    bool stop_level = true;
    stopped = s.uart.run(piece_.seg, lim, [&](const UartByte& b) {
      if (take_byte(s, b.value, b.framing_error, b.time_ps, stop_at_packet, out)) return true;
      if (!x || b.start_ps < x->start_ps) return false;
      const std::int64_t c = x->cell_of(b.start_ps);
      if (c < piece_.clean_from || b.start_ps - (x->start_ps + c * x->cell_ps) >= s.uart.tick_ps())
        return false;
      locked = c;  // a frame started on the boundary of cell c, no bit error from c on
      frame_start = b.start_ps;
      stop_level = !b.framing_error;
      return true;
    });
    if (locked < 0) break;
    stopped = decode_bytes(s, lim, locked, frame_start, stop_level, stop_at_packet, out);
    if (stopped) break;
    x = nullptr;  // the rest of this call: at most a partial byte before lim
  }
  s.t = stopped ? s.last_byte_ps + 1 : std::max(s.t, limit);
  return stopped;
}

bool Transceiver::decode_bytes(RxState& s, Ps lim, std::int64_t locked, Ps frame_start,
                               bool stop_level, bool stop_at_packet, DeframedPacket* out) {
  if (chain_decode_ && piece_.tx->in_range >= ch_.params().uart.acquire_min_receivers) {
    const int r = decode_chain(s, lim, locked, frame_start, stop_at_packet, out);
    if (r >= 0) return r > 0;
  }
  const Transmission& x = *piece_.tx;
  const auto n = static_cast<std::int64_t>(x.cells.size());
  const std::uint64_t* w = x.cells.words().data();
  std::int64_t c = locked;
  bool prev = stop_level;
  for (;;) {
    // The hunt resumes inside cell c + 9: the next start bit is the next falling edge.
    const auto k = static_cast<std::int64_t>(detail::next_falling_edge(
        w, static_cast<std::size_t>(n), static_cast<std::size_t>(c + 10), true));
    if (k + 10 > n) break;  // no whole frame left in the transmission
    const Ps st = s.uart.frame_start_after(frame_start, x.start_ps + k * x.cell_ps);
    const Ps t = s.uart.byte_time(st);
    if (t >= lim) break;
    frame_start = st;
    c = k;
    ++s.stats.byte_decoded;
    const auto i = static_cast<std::uint64_t>(k + 1);
    std::uint64_t v = w[i >> 6] >> (i & 63);
    if ((i & 63) > 55) v |= w[(i >> 6) + 1] << (64 - (i & 63));
    prev = ((v >> 8) & 1u) != 0;
    if (take_byte(s, static_cast<std::uint8_t>(v), !prev, t, stop_at_packet, out)) {
      s.uart.resume_after_frame(frame_start, prev);
      return true;
    }
  }
  s.uart.resume_after_frame(frame_start, prev);
  return false;
}

namespace {
// What Deframer::packet_into writes.
void copy_packet(const DeframedPacket& from, DeframedPacket& to) {
  to.sender = from.sender;
  to.length = from.length;
  std::copy_n(from.data.begin(), from.length, to.data.begin());
  to.corrupt = from.corrupt;
}
}  // namespace

int Transceiver::decode_chain(RxState& s, Ps lim, std::int64_t locked, Ps frame_start,
                              bool stop_at_packet, DeframedPacket* out) {
  Transmission& x = *piece_.tx;
  const FramingParams& f = ch_.params().framing;
  if (s.deframer.in_packet()) return -1;  // it would take the bytes before the SOM
  const Ps tick = s.uart.tick_ps();
  // Frame j of the walk starts at the first tick of the grid frame_start + Z tick at or
  // after its edge.
  const auto start_of = [&](std::int64_t cell) {
    const Ps b = x.start_ps + cell * x.cell_ps;
    Ps r = (frame_start - b) % tick;
    if (r < 0) r += tick;
    return b + r;
  };
  // The frames up to the first SOM without a framing error: an idle deframer ignores them.
  const CleanLock& lock = x.clean_lock(locked, f);
  if (lock.som_cell < 0 || s.uart.byte_time(start_of(lock.som_cell)) >= lim) return -1;
  const std::uint64_t pre = lock.frames_before, pre_errors = lock.errors_before;
  const CleanTail& tail = x.clean_tail(lock.som_cell, f);
  const auto frame = [&](int j) -> const CleanFrame& {
    return tail.frames[static_cast<std::size_t>(j)];
  };
  // The tail's frames delivered before lim form a prefix (their instants increase).
  int lo = 1, hi = static_cast<int>(tail.frames.size());
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (s.uart.byte_time(start_of(frame(mid).cell)) < lim) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const int nlim = lo;
  Ps fs = frame_start;
  bool prev = true;
  const auto finish = [&](bool stopped) {
    s.uart.resume_after_frame(fs, prev);
    return stopped ? 1 : 0;
  };
  const auto consume = [&](int from, int to) {  // counters of tail frames [from, to)
    const auto nb = static_cast<std::uint64_t>(to - from);
    s.stats.bytes += nb;
    s.stats.byte_decoded += nb;
    s.stats.framing_errors += static_cast<std::uint64_t>(tail.errors(from, to));
  };
  const auto step = [&](int j) {  // one frame, as decode_bytes() reads it
    fs = start_of(frame(j).cell);
    prev = !frame(j).framing_error;
    ++s.stats.byte_decoded;
    return take_byte(s, frame(j).value, frame(j).framing_error, s.uart.byte_time(fs),
                     stop_at_packet, out);
  };
  s.stats.bytes += pre;
  s.stats.byte_decoded += pre;
  s.stats.framing_errors += pre_errors;
  step(0);       // the SOM: the deframer starts a packet
  int done = 0;  // last frame consumed
  for (const CleanTail::Completion& c : tail.completions) {
    if (c.index >= nlim) break;
    consume(done + 1, c.index + 1);
    ++s.stats.chain_jumps;
    s.deframer = c.after;
    done = c.index;
    fs = start_of(frame(done).cell);
    prev = !frame(done).framing_error;
    const Ps t = s.uart.byte_time(fs);
    ++s.stats.packets;
    s.last_byte_ps = t;
    DeframedPacket& p = stop_at_packet ? *out : scratch_;
    copy_packet(c.packet, p);
    if (p.corrupt) ++s.stats.corrupt_packets;
    if (stop_at_packet) return finish(true);
    deliver(p, ceil_time(t));
    // The rest byte by byte, from the receiver's state after the callback.
    for (int j = done + 1; j < nlim; ++j)
      if (step(j)) return finish(true);
    return finish(false);
  }
  // No packet completes among frames (done, nlim).
  if (nlim - 1 > done) {
    consume(done + 1, nlim);
    ++s.stats.chain_jumps;
    if (nlim == static_cast<int>(tail.frames.size())) {
      s.deframer = tail.end;
    } else {
      for (int i = done + 1; i < nlim; ++i) {
        [[maybe_unused]] const bool completed =
            s.deframer.push(frame(i).value, frame(i).framing_error);
        assert(!completed);
      }
    }
    fs = start_of(frame(nlim - 1).cell);
    prev = !frame(nlim - 1).framing_error;
  }
  return finish(false);
}

void Transceiver::deliver(const DeframedPacket& p, des::Time at) {
  if (!on_receive_) return;
  fill(p, at);
  emit();
}

void Transceiver::fill(const DeframedPacket& p, des::Time at) {
  // A callback may make this receiver deliver again (a reply sent at once commits its
  // decode): nested deliveries use their own packet.
  ReceivedPacket& rp = delivering_ == 0 ? rx_packet_ : nested_.emplace_back();
  rp.receiver = id_;
  rp.sender = p.sender;
  rp.data.assign(p.data.begin(), p.data.begin() + p.length);
  rp.arrival = at;
  rp.corrupt = p.corrupt;
}

void Transceiver::emit() {
  const bool outer = delivering_ == 0;
  ++delivering_;
  if (outer) {
    on_receive_(rx_packet_);
  } else {
    const ReceivedPacket rp = std::move(nested_.back());
    nested_.pop_back();
    on_receive_(rp);
  }
  --delivering_;
}

void Transceiver::on_event() {
  pending_ = {};
  if (lazy_) {
    // A lazy noise checkpoint: nothing was decoded ahead, and nothing completes before it.
    lazy_ = false;
    [[maybe_unused]] const bool stopped = decode(committed_, piece_.limit_ps, true, &ahead_packet_);
    assert(!stopped);
    ahead_has_packet_ = false;
  } else {
    committed_ = ahead_;
  }
  ahead_valid_ = false;
  if (ahead_has_packet_) {
    if (!on_receive_) {
      speculate();
      return;
    }
    fill(ahead_packet_, sim_.now());
    speculate();
    emit();
    return;
  }
  // Noise checkpoint: continue the same run of noise cells.
  const Ps t = piece_.limit_ps;
  const double theta = theta_at(t);
  build_noise(t, piece_.run_t0, piece_.run_key, piece_.seg.level_at(t - 1));
  piece_.start_ps = t;
  theta_start_ = theta;
  speculate();
}

}  // namespace gremlins::phy
