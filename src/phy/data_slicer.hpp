#pragma once
// The data slicer of the ASK receiver (thesis appendix B: "a capacitor which charges as
// incoming data begins to appear ... requires many high-low data transitions in order to
// properly stabilize").
//
// Model, per line cell k (one transmitted bit) of a carrier-present piece, in units of
// the received carrier level A (carrier on = 1, off = 0):
// - The threshold theta is the RC average of the noise-free detector output x:
//     theta(k+1) = theta(k) + alpha (x(k) - theta(k)),  alpha = 1 - exp(-T_cell / tau),
//   and the decision is taken at mid-cell against
//     theta_mid(k) = theta(k) + alpha_half (x(k) - theta(k)), alpha_half = 1 - exp(-T/2tau).
//   With no carrier the threshold relaxes to the noise mean 0 (theta *= exp(-dt/tau)),
//   so a carrier appearing after a silence first meets theta ~ 0: every 0 bit is then a
//   coin toss until transitions charge the capacitor, and long runs of equal bits drag
//   theta toward the run's level, thinning its margin.
// - The decision margin is m = 1 - theta_mid for a 1, theta_mid for a 0; with Gaussian
//   detector noise of standard deviation sigma (in units of A, sigma = 10^(-snr_eff/20))
//   the cell is read wrong with probability Q(m / sigma). Cells are decided
//   independently; sub-cell glitches are not modelled.
// - Ideal slicer (rc = false): theta_mid = 1/2 always.
// - With no carrier at all the output is noise: independent fair random cells.
//
// Margins are quantised to the nearest 1/256 of A (bin 0 counts as 1/512). sigma = 0 is
// a noiseless channel: no errors at all.
// Errors are drawn per 16-cell block. If the block's largest error probability p_max is
// small (<= 1/8), a Bernoulli process at p_max is sampled through geometric gaps (one
// hash and a compare per error-free block) and each candidate is kept with probability
// p/p_max (thinning: exactly one Bernoulli(p) per cell). Otherwise each cell is compared
// with its own 32-bit uniform (p resolved to 2^-32).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "phy/bit_vector.hpp"

namespace gremlins::phy {

// Cells per error-drawing block.
inline constexpr std::int64_t kBlock = 16;

// The slicer over one run of clean cells, from its first covered cell start_cell with
// threshold theta0. Built eagerly: the threshold at each block's first covered cell, the
// final threshold and each block's least quantised margin (the quantisation is monotone,
// so that is the quantised least margin). Per-cell margins and thresholds are recomputed
// from their block's threshold on demand, with the same arithmetic in the same order, so
// they are those of a cell-by-cell pass; margins of a block are kept once computed (only
// blocks that can err are ever read). A track refers to the cells it was built from:
// they must outlive it and not change (a Transmission's cells, a receiver's own copy).
struct SlicerTrack {
  std::int64_t start_cell = 0;           // cells before it are not covered
  double theta0 = 0;                     // threshold at the start of start_cell
  std::vector<std::uint8_t> block_qmin;  // per kBlock-cell block, min q over covered cells
  std::vector<std::uint8_t> tail_qmin;   // per block b, min of block_qmin over blocks >= b

  // Threshold at the start of absolute cell c (start_cell <= c <= size), as a float
  // (the precision the track has always kept).
  double theta_at(std::int64_t c) const;
  // Quantised margin of cell c (0 <= c < size); cells before start_cell read 255.
  std::uint8_t q(std::int64_t c) const;
  // The margins of block b's cells, indexed by absolute cell (valid for the block's cells;
  // those before start_cell read 255).
  const std::uint8_t* block_margins(std::int64_t b) const {
    if (!q_ready_[static_cast<std::size_t>(b)]) fill_block(b);
    return q_.data();
  }
  std::int64_t end_cell() const { return n_; }

  // Set by the builders (data_slicer.cpp).
  const std::uint64_t* words_ = nullptr;
  std::int64_t n_ = 0;
  double alpha_ = 1, alpha_half_ = 1;
  bool rc_ = true;
  std::vector<double> block_theta_;  // threshold at the first covered cell of block
                                     // start_cell / kBlock + i
  double end_theta_ = 0;
  mutable std::vector<std::uint8_t> q_;        // per cell, where q_ready_
  mutable std::vector<std::uint8_t> q_ready_;  // per block

 private:
  void fill_block(std::int64_t b) const;
};

struct SlicerCoefficients {
  double alpha = 1;       // per cell
  double alpha_half = 1;  // per half cell
  bool rc = true;
  static SlicerCoefficients make(double cell_s, double tau_s, bool rc);
};

// The threshold trajectory over clean cells [start_cell, clean.size()).
SlicerTrack make_slicer_track(const BitVector& clean, std::int64_t start_cell, double theta0,
                              const SlicerCoefficients& k);
// The same into `out`, reusing its storage.
void fill_slicer_track(SlicerTrack& out, const BitVector& clean, std::int64_t start_cell,
                       double theta0, const SlicerCoefficients& k);
// make_slicer_track for several arriving thresholds over the same cells at once
// (out[i] for theta0[i]; the same values, the independent lanes computed side by side).
void make_slicer_tracks(const BitVector& clean, std::int64_t start_cell,
                        std::span<const double> theta0, const SlicerCoefficients& k,
                        std::span<SlicerTrack* const> out);

// Per-receiver error probabilities for each quantised margin at one noise level.
class ErrorTable {
 public:
  explicit ErrorTable(double sigma = 0);
  double sigma() const { return sigma_; }
  double p(std::uint8_t q) const { return block_[q].p; }
  // The smallest q from which every p(q') (q' >= q) is 0 (256 if none): a block whose
  // least margin is at or above it cannot err, known without reading the table's rows.
  int zero_from() const { return zero_from_; }
  // Flips cells [from, to) (absolute cell indices) of `words`, a copy of the clean cells
  // whose element 0 is absolute word `w0`, per the track's margins. Draws come from
  // `key` (noise.hpp) and depend only on (key, absolute cell), not on from/to.
  void apply(std::uint64_t* words, std::int64_t w0, const SlicerTrack& track, std::int64_t from,
             std::int64_t to, std::uint64_t key) const;
  // The same Bernoulli(p) per cell, drawn per packet (SlicerParams::packet_error_draws):
  // the candidates of the per-block bound p_max form one inhomogeneous Bernoulli process
  // over [from, to), sampled by inversion: an exponential variate E is spent at
  // -ln(1 - p_max) per cell, block by block, and a candidate falls where it runs out (so
  // P(candidate at a cell | none before) = p_max exactly); candidates are thinned to p
  // as in apply(), blocks with p_max > 1/8 get one uniform per cell. Once the bound over
  // the whole rest of the packet (tail_qmin) expects at most one candidate there, the
  // rest is one homogeneous process at that bound, thinned to each cell's p: a settled
  // packet at a good SNR costs a few blocks and one variate. Equal to apply() in
  // distribution, not draw for draw, and the draws depend on [from, to): one call per key.
  void apply_packet(std::uint64_t* words, std::int64_t w0, const SlicerTrack& track,
                    std::int64_t from, std::int64_t to, std::uint64_t key) const;

 private:
  // What every drawn block reads, side by side (one cache line per margin, not two: at
  // 1000 receivers each receiver's table is cold when its packet arrives).
  struct BlockRow {
    double p = 0;
    std::uint64_t none = 0;  // P(no candidate in kBlock cells) * 2^64
  };
  double sigma_;
  int zero_from_ = 256;
  std::array<BlockRow, 256> block_{};
  std::array<double, 256> log1m_p_{};
  std::array<std::uint64_t, 256> thr32_{};  // p * 2^32
  std::array<double, 256> hazard_{};        // -ln(1 - p) per cell
  static constexpr double kDirectAbove = 1.0 / 8;
};

// Standard deviation of detector noise relative to the carrier level for a given
// effective SNR in dB (infinite SNR -> 0).
double sigma_for_snr_db(double snr_eff_db);

}  // namespace gremlins::phy
