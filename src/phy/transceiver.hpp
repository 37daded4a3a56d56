#pragma once
// A half-duplex AM-RTD-315-style transceiver on a Channel: its radio states, its
// transmitter, and its receiver chain (data slicer -> ATmega8515 UART -> deframer).
//
// Radio states (times in params.hpp):
//   off --power_on()--> starting --rx_turn_on--> rx
//   rx --send()--> turnaround --turnaround--> tx (queued packets back to back)
//      --queue empty--> turnaround --turnaround--> rx
// Only in rx does the receiver decode; entering rx resets the UART (a random sample-clock
// phase, previous sample = current line level), the deframer and the slicer threshold
// (0, the noise mean: the module's slicer capacitor starts discharged).
//
// Receiver line (see data_slicer.hpp for the slicer model): between carrier events the
// line is one "piece":
//   - no carrier in range: fair random noise cells (noise_cell_s, default one bit time);
//   - one carrier (or one that captures): that transmission's cells with this receiver's
//     bit errors;
//   - several carriers, no capture: the cells of the earliest-started one, each read as
//     the OR of every in-range carrier at that cell's centre; noise at the SNR of the
//     strongest. Capture (capture_threshold_db > 0): if the strongest in-range signal
//     exceeds each other by at least the threshold, the others are ignored.
//
// Decoding without per-bit events. When the line changes (carrier start/stop, rx on) the
// receiver commits its decode up to now, builds the new piece and decodes ahead on a copy
// of its state until the first packet completes or the piece ends; it schedules one
// kernel event at that packet's arrival (or, in noise, a checkpoint after 128, 256, ...
// up to 4096 cells; noise decoding starts only after the other events of its instant).
// Noise is decoded lazily: before the earliest instant a packet can complete from the
// receiver's state (UartReceiver::earliest_byte_ps, Deframer::bytes_to_complete) nothing
// is decoded ahead; the first window after a carrier, and any window the bound covers,
// only schedules a checkpoint there, and a carrier that starts first decodes the gap.
// If the line changes before that event, the event is cancelled and the decode is redone
// from the committed state up to the change; the noise is counter-based (noise.hpp), so
// a redo sees the same bits. Kernel events per packet per receiver: O(1).
//
// Byte-level decoding (UartParams::byte_decode, default on): on a single-carrier piece
// the receiver notes the first cell after its last bit error. Once its UART delivers a
// byte whose start bit began on a cell boundary (within one sample tick) at or after that
// cell, the UART's future on this piece is fixed by the transmitted cells: each next
// frame starts at the next falling edge after the previous frame's stop cell, on the
// receiver's tick grid (UartReceiver::frame_start_after), and reads its 10 cells, framing
// errors included (a UART misaligned in the preamble stays misaligned until the sync
// bytes realign it, as when sampling). Those frames are read from the cells instead of
// sampling their bits; a frame that would end at or after the decode limit or past the
// transmission is left to the sampling UART, resumed in the exact state it would have had.
// The result (bytes, times, packets, counters) is identical to sampling every bit.
// With UartParams::acquire_shortcut (default on) those frames, and what the deframer makes
// of them from the first SOM on, are computed once per transmission and lock cell
// (clean_decode.hpp); each receiver feeds its own deframer the bytes up to that SOM, then
// jumps from packet to packet, its frame instants in closed form on its own sample grid.
// After a packet delivered during a commit (whose callback may act on this receiver) it
// continues byte by byte. Identical results again.

#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include "des/simulator.hpp"
#include "phy/channel.hpp"
#include "phy/data_slicer.hpp"
#include "phy/framing.hpp"
#include "phy/line.hpp"
#include "phy/received_packet.hpp"
#include "phy/uart_receiver.hpp"

namespace gremlins::phy {

enum class RadioState : std::uint8_t { off, starting, rx, turnaround, tx };

struct ReceiverStats {
  std::uint64_t bytes = 0;
  std::uint64_t framing_errors = 0;
  std::uint64_t packets = 0;
  std::uint64_t corrupt_packets = 0;
  std::uint64_t redecodes = 0;     // speculative decodes discarded by an earlier line change
  std::uint64_t byte_decoded = 0;  // bytes of `bytes` read by byte-level decoding
  std::uint64_t chain_jumps = 0;   // packets and tails taken from a shared CleanTail
};

class Transceiver {
 public:
  Transceiver(Channel& ch, int id, Position at);
  Transceiver(const Transceiver&) = delete;
  Transceiver& operator=(const Transceiver&) = delete;

  int id() const { return id_; }
  // The sender id byte this radio puts in its packets: 0x80 | (id & 0x7F). Bit 7 set keeps
  // it clear of the framing markers (SOM 0x02, EOM 0x03, ESC 0x10 by default; markers are
  // checked to be below 0x80 when escaping is off) and of the all-zero byte (a 9-cell run
  // of zeros); ids above 127 share a byte, the MAC carries full ids in its messages.
  std::uint8_t address() const { return static_cast<std::uint8_t>(0x80 | (id_ & 0x7F)); }
  Position position() const { return pos_; }
  // Takes effect for transmissions that start afterwards.
  void set_position(Position p) { pos_ = p; }
  RadioState state() const { return state_; }
  // An in-range carrier of another radio is on the air now.
  bool carrier_present() const { return !active_.empty(); }
  // An in-range carrier of another radio was on the air at some instant of [from, now]
  // (the detector saw energy): false for a packet the receiver decoded from its own noise
  // in silence (no carrier = fair random cells, which a deframer can read as a packet).
  bool carrier_since(des::Time from) const {
    return !active_.empty() || (carrier_seen_ && carrier_end_ >= from);
  }
  bool listening() const { return state_ == RadioState::rx; }

  void power_on();
  // Switches the radio off at once: the send queue is dropped and no timer of the radio
  // survives. A packet already on the air finishes (the channel does not model cutting a
  // carrier short), but its end no longer moves the radio (it stays off until power_on).
  void power_off();
  // Queues a packet (sender id byte = address(), framed per FramingParams). Ignored while
  // the radio is off.
  void send(std::span<const std::uint8_t> data);
  // Queues raw wire bytes (already framed), e.g. for experiments on the framing itself.
  void send_wire(std::vector<std::uint8_t> bytes);

  void on_receive(std::function<void(const ReceivedPacket&)> f) { on_receive_ = std::move(f); }
  // Called when a queued packet has left the antenna.
  void on_sent(std::function<void()> f) { on_sent_ = std::move(f); }

  // Receiver counters for the decode committed so far.
  const ReceiverStats& stats() const { return committed_.stats; }
  std::size_t queued() const { return queue_.size(); }

  // Received power (dBm) of a transmission from `from`, memoised for the last position
  // pair (robots rarely move between packets).
  double power_from(Position from);

  // The slicer threshold this receiver would meet a carrier starting now with, if that
  // carrier would be the only one it hears (Channel prepares those tracks side by side).
  bool lone_arrival_theta(double* theta) const;

  // Channel callbacks.
  void carrier_start(Transmission& tx, double p_dbm);
  void carrier_stop(Transmission& tx);
  void transmission_done();

 private:
  struct RxState {
    UartReceiver uart;
    Ps t = 0;  // decoded up to (exclusive)
    Ps last_byte_ps = 0;
    ReceiverStats stats;
    Deframer deframer;  // last: its body buffer is mostly never touched
  };
  struct Active {
    Transmission* tx;
    double p_dbm;
  };
  enum class PieceKind : std::uint8_t { noise, carrier };
  static constexpr std::int64_t kNoClean = INT64_MAX;
  struct Piece {
    PieceKind kind = PieceKind::noise;
    LineSegment seg;
    Ps limit_ps = 0;  // decode-ahead horizon (a whole ns)
    // carrier pieces
    const SlicerTrack* track = nullptr;
    Transmission* tx = nullptr;
    std::int64_t base_cell = 0;  // tx cell index of seg cell 0
    Ps start_ps = 0;
    // First tx cell from which the line equals tx->cells up to the transmission's end
    // (no bit error from there on); kNoClean for superposed carriers.
    std::int64_t clean_from = kNoClean;
    // noise pieces: a run of cells on one grid
    Ps run_t0 = 0;
    std::uint64_t run_key = 0;
  };

  double theta_at(Ps t) const;
  void enter_rx();
  void leave_rx();
  void commit_to(Ps t);
  void build_piece(Ps t, double theta);
  void build_noise(Ps t, Ps run_t0, std::uint64_t run_key, bool before);
  void speculate();
  // Earliest instant a packet can complete from decoder state s (a lower bound).
  Ps packet_horizon_ps(const RxState& s) const;
  bool decode(RxState& s, Ps limit, bool stop_at_packet, DeframedPacket* out);
  // Byte-level decode (UartParams::byte_decode) of the clean tail of a carrier piece after
  // the frame that started at frame_start on the boundary of cell `locked` (its stop bit
  // read as stop_level); see decode().
  bool decode_bytes(RxState& s, Ps lim, std::int64_t locked, Ps frame_start, bool stop_level,
                    bool stop_at_packet, DeframedPacket* out);
  // decode_bytes() through the transmission's shared CleanTail (UartParams::
  // acquire_shortcut): 1 stopped at a packet, 0 done up to lim, -1 not applicable (nothing
  // consumed: the deframer is inside a packet, no SOM follows or it ends at or after lim).
  int decode_chain(RxState& s, Ps lim, std::int64_t locked, Ps frame_start, bool stop_at_packet,
                   DeframedPacket* out);
  // Feeds one decoded byte to the deframer; true if the caller must stop (a packet
  // completed with stop_at_packet). Inline: most bytes are the noise's, which an idle
  // deframer ignores.
  bool take_byte(RxState& s, std::uint8_t value, bool framing_error, Ps time_ps,
                 bool stop_at_packet, DeframedPacket* out) {
    ++s.stats.bytes;
    s.stats.framing_errors += framing_error ? 1u : 0u;
    if (!s.deframer.push(value, framing_error)) return false;
    return packet_done(s, time_ps, stop_at_packet, out);
  }
  // take_byte() once the deframer has completed a packet.
  bool packet_done(RxState& s, Ps time_ps, bool stop_at_packet, DeframedPacket* out);
  void deliver(const DeframedPacket& p, des::Time at);
  // deliver() in two steps: copy the packet out, then call on_receive_ with it.
  void fill(const DeframedPacket& p, des::Time at);
  void emit();
  void on_event();
  void start_next_tx();

  // Members in order of use: what every carrier start and stop touches first (at 1000
  // receivers a packet meets each receiver's state cold), the bulky and rarely used last.
  Channel& ch_;
  des::Simulator& sim_;
  int id_;
  Position pos_;
  RadioState state_ = RadioState::off;
  std::uint64_t noise_key_;
  bool byte_decode_;
  bool chain_decode_;          // byte_decode_ and UartParams::acquire_shortcut
  bool carrier_seen_ = false;  // some in-range carrier has stopped (carrier_end_ valid)
  bool ahead_valid_ = false;
  bool lazy_ = false;  // pending_ is a lazy noise checkpoint (speculate())
  bool ahead_has_packet_ = false;
  bool noise_started_ = false;
  int delivering_ = 0;
  std::vector<Active> active_;
  des::Time carrier_end_{};  // when the last in-range carrier stopped
  Position memo_from_{1e300, 1e300}, memo_at_{1e300, 1e300};
  double memo_p_ = 0;
  // The error table of the last carrier level this receiver decoded at (Channel cache
  // generation memo_table_gen_).
  const ErrorTable* memo_table_ = nullptr;
  double memo_table_p_ = 0;
  std::uint64_t memo_table_gen_ = 0;
  des::EventId pending_;
  Piece piece_;
  double theta_start_ = 0;  // slicer threshold at piece_.start_ps
  std::uint64_t piece_serial_ = 0;
  std::vector<std::uint64_t> buf_;
  std::function<void(const ReceivedPacket&)> on_receive_;

  // receiver decoder states
  RxState committed_;
  RxState ahead_;

  // transmitter
  std::deque<std::vector<std::uint8_t>> queue_;
  des::EventId radio_event_;
  std::function<void()> on_sent_;

  DeframedPacket ahead_packet_;
  DeframedPacket scratch_;
  ReceivedPacket rx_packet_;  // reused: no allocation per delivered packet
  std::vector<ReceivedPacket> nested_;
  BitVector private_clean_;
  SlicerTrack private_track_;
  des::Engine clock_rng_;
};

}  // namespace gremlins::phy
