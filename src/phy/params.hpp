#pragma once
// Every parameter of the PHY in one place: value, unit, default, the reason for the
// default and a source where one exists. The thesis (sections 4.2, 5.4.3, appendix B)
// names the hardware (Abacom AM-RTD-315, 315 MHz ASK; ATmega8515 UART) and the packet
// layout but gives almost no numbers; every number below that is not from the thesis is
// an assumption stated as such. sim/experiments/phy_params.cpp exposes all of them to
// experiment files with the same defaults (keep the two in step).

#include <cstdint>
#include <vector>

namespace gremlins::phy {

struct RadioParams {
  // 2400 bit/s. The thesis does not give the AM-RTD-315's rate. Abacom's AM-series
  // hybrids are specified for data up to a few kbit/s and 2400 baud is the customary UART
  // rate for such superregenerative ASK links (and is an exact UBRR divisor of the usual
  // AVR crystals).
  double bit_rate_bps = 2400.0;
  // Transmitter output power, dBm. Assumption: -10 dBm, a small 315 MHz hybrid with a
  // short whip antenna (effective radiated power well below the module's rail power).
  double tx_power_dbm = -10.0;
  // Log-distance path loss PL(d) = PL(d0) + 10 n log10(d / d0) for d >= d0, PL(d0) below.
  // Reference loss at d0 = 1 m: free-space 20 log10(4 pi d0 / lambda) at 315 MHz
  // (lambda = 0.952 m) = 22.4 dB (Friis). Exponent 3.0: indoor, obstructed line of sight
  // (Rappaport, Wireless Communications, table 4.2 gives 2.7-3.5 for urban/indoor).
  double path_loss_exponent = 3.0;
  double reference_distance_m = 1.0;
  double reference_loss_db = 22.4;
  // Noise power at the detector, dBm: kTB over a ~1 MHz superregenerative bandwidth
  // (-114 dBm) plus a 9 dB noise figure. Assumption.
  double noise_floor_dbm = -105.0;
  // Below this received power the receiver hears nothing (no carrier, no interference):
  // -100 dBm, the order of sensitivity quoted for superregenerative 315/433 MHz modules.
  double sensitivity_dbm = -100.0;
  // Loss of the superregenerative detector and slicer against an ideal comparator, dB:
  // the effective per-bit SNR is snr - detector_loss. Assumption (uncalibrated), chosen
  // so that a 20 dB link has a bit error rate near 2e-4 (see docs/phy.md).
  double detector_loss_db = 3.0;
  // Overlapping carriers superpose as on-off keying does: a bit reads 1 when any
  // in-range sender's carrier is on. If capture_threshold_db > 0 and the strongest
  // signal exceeds every other by at least that much, the weaker ones are ignored.
  // 0 = no capture (the default: the thesis's TDMA exists because collisions destroy).
  double capture_threshold_db = 0.0;
  // Transceiver timings, s. Assumptions, typical of AM hybrid transceivers' datasheets:
  // receiver start-up after power-on 3 ms, TX<->RX turnaround 1 ms.
  double rx_turn_on_s = 3e-3;
  double turnaround_s = 1e-3;
};

// Shortest noise cell, s: 1 us, 400 cells per bit at 2400 bit/s and far beyond the
// bandwidth of any ASK receiver. Shorter cells only cost time (a receiver decodes every
// cell; 1 ps cells would take one kernel event per 128 ps), and cells below the
// picosecond clock's resolution would be empty.
inline constexpr double kMinNoiseCellS = 1e-6;

struct SlicerParams {
  // Time constant of the RC averaging that sets the data slicer's threshold, s.
  // Assumption: 4 ms = 9.6 bit times at 2400 bit/s, the longest that the thesis's
  // 5-byte preamble (50 bits = 5.2 tau) still settles to within 0.5% of the mid level;
  // a run of 9 equal bits (a 0x00 or 0xFF frame) then drags the threshold 61% of the way
  // toward the run's level. The AM-RTD-315's actual value is not published in the thesis.
  double time_constant_s = 4e-3;
  // With no carrier the receiver outputs noise: random bits with this cell length, s;
  // 0 means one bit time. (Real AGC'd ASK receivers chatter at up to their bandwidth;
  // bit-time cells are the model's simplification.) Nonzero values must be at least
  // kMinNoiseCellS.
  double noise_cell_s = 0.0;
  // false = ideal slicer (threshold always at half the signal level).
  bool rc = true;
  // Bit-error probabilities are evaluated at the effective SNR rounded to a multiple of
  // this, dB (0 = at the exact received power). The channel keeps one error table per
  // grid point, shared by every receiver, so a team with many distinct link strengths
  // (or moving robots) never rebuilds tables. Assumption: 0.02 dB, at most 0.01 dB off,
  // which changes an error probability near 1e-3 by about 1% (d ln p / d snr ~ x^2 ln10/20
  // with x = margin / sigma ~ 3): far below the uncertainty of detector_loss_db.
  double snr_step_db = 0.02;
  // How bit errors are drawn (data_slicer.hpp). true: per packet, one exponential
  // variate spent block by block across the receiver's copy of the packet (an error-free
  // block costs a subtraction). false (default): per 16-cell block, one hash per block.
  // The two give the same error distribution, not the same draws
  // (tests/phy/data_slicer_test.cpp and channel_test.cpp compare them). The per-packet
  // path saves 5-8 % at 1000 robots and nothing measurable at 100; it is not the default
  // because every published figure that depends on bit errors would move draw for draw
  // for that gain (docs/phy.md). Not a model parameter: a choice of algorithm.
  bool packet_error_draws = false;
};

struct UartParams {
  // Receiver clock error, parts per million; positive = the receiver's sampling clock
  // runs fast. 0 by default (crystal clocks are within +-100 ppm; UBRR rounding for
  // 2400 baud on a 7.3728 MHz crystal is exact). The transmitter is exact.
  double clock_offset_ppm = 0.0;
  // How a receiver decodes an error-free stretch of one carrier. true (default): once its
  // UART has read a byte that starts on one of the transmission's byte boundaries and no
  // bit error follows in the piece, the remaining whole bytes are taken from the
  // transmitted cells, their sampling instants computed in closed form on the receiver's
  // sample grid (uart_receiver.hpp); the bytes, their times, the packets and every counter
  // are identical to sampling each bit (tests/phy/transceiver_test.cpp compares the two
  // on noisy, colliding teams). false: every bit is sampled (the reference path). Not a
  // model parameter: a choice of algorithm, kept so the equivalence can be rechecked.
  bool byte_decode = true;
  // With byte_decode: what a UART reads after such a byte is the same for every receiver
  // of the transmission (only the instants differ, each in closed form on the receiver's
  // grid), and the deframer forgets its past at the first SOM; true (default): the frames
  // and the deframer's packets from that SOM on are computed once per transmission and
  // each receiver jumps from packet to packet (clean_decode.hpp); false: each receiver
  // feeds every byte to its deframer (the reference path). Identical results; not a model
  // parameter.
  bool acquire_shortcut = true;
  // With acquire_shortcut: the shared decode only for a transmission at least this many
  // receivers are in range of (listening or not: one that switches on during it decodes
  // it too). Computing a transmission's frames and packets costs about one receiver's
  // byte decode, so it pays from about four receivers on (the 3-robot mission is about
  // 2 % faster without it, a 6-robot one about 3 % slower); 1 = always. Identical results
  // either way; not a model parameter.
  int acquire_min_receivers = 4;
};

struct FramingParams {
  // Training bytes: 0x55 x 5 (thesis appendix B: "10101010 (hex value 0x55) is
  // transmitted five times").
  std::uint8_t preamble_byte = 0x55;
  int preamble_len = 5;
  // Synchronisation bytes of appendix B, MSB-first byte values, sent LSB first like any
  // UART byte.
  std::vector<std::uint8_t> sync = {0x44, 0x11, 0x45, 0x15};
  // Markers: the thesis gives none of these values. ASCII STX/ETX/DLE are the customary
  // choice; none of them appears among the bytes a misaligned UART reads out of the
  // preamble and sync bytes (docs/phy.md).
  std::uint8_t som = 0x02;
  std::uint8_t eom = 0x03;
  std::uint8_t esc = 0x10;
  // Options beyond the thesis (off by default to reproduce it): escaping of SOM/EOM/ESC
  // in id and data (ESC, byte ^ 0x20), and a CRC-16/CCITT-FALSE over id and data, sent
  // big-endian before EOM.
  bool escaping = false;
  bool crc = false;
  // A receiver abandons a packet whose body exceeds this many bytes (firmware buffer).
  int max_body_bytes = 64;
};

struct PhyParams {
  RadioParams radio;
  SlicerParams slicer;
  UartParams uart;
  FramingParams framing;
};

// The PHY's clock is int64 picoseconds (line.hpp): it covers 2^63 ps = 106.7 days. Runs
// that use the PHY must end well inside that; experiments reject longer durations.
inline constexpr double kMaxSimulatedS = 100.0 * 86400.0;

}  // namespace gremlins::phy
