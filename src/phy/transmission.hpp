#pragma once
// One transmission on the shared channel: the line cells a transmitter keys (carrier on
// for a 1), from start_ps for cells * cell_ps, sent from a fixed position (positions are
// read when the transmission starts; propagation delay, < 1 us indoors, is ignored).
// Every receiver in range sees these same cells; each decodes its own noisy copy.
//
// The slicer trajectory over the cells depends only on the cells, the first cell a
// receiver sees and the threshold it arrives with, so it is computed once per distinct
// (first cell, threshold) and shared by every receiver that matches exactly (typically
// all receivers that heard the previous transmission too). Likewise what a UART reads
// from an error-free stretch from a SOM on (clean_decode.hpp), per SOM cell.

#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <vector>

#include "phy/bit_vector.hpp"
#include "phy/clean_decode.hpp"
#include "phy/data_slicer.hpp"
#include "phy/line.hpp"
#include "phy/path_loss.hpp"

namespace gremlins::phy {

struct Transmission {
  std::uint64_t serial = 0;
  int sender = -1;
  Position from;
  Ps start_ps = 0;
  Ps cell_ps = 1;
  BitVector cells;
  // The bytes whose 8N1 cells `cells` are (uart_line_bits), when known (the channel sets
  // both; empty otherwise): a receiver locked on a byte boundary then reads the bytes
  // themselves instead of scanning the cells for frames (same frames, clean_decode.hpp).
  std::vector<std::uint8_t> wire;
  // Receivers in range of it, listening or not (one that switches on during it decodes
  // it too): UartParams::acquire_min_receivers.
  int in_range = 0;

  Ps end_ps() const { return start_ps + static_cast<Ps>(cells.size()) * cell_ps; }
  // Carrier at time t (false outside the transmission).
  bool carrier_at(Ps t) const {
    if (t < start_ps || t >= end_ps()) return false;
    return cells.get(static_cast<std::size_t>((t - start_ps) / cell_ps));
  }
  std::int64_t cell_of(Ps t) const { return (t - start_ps) / cell_ps; }

  const SlicerTrack& track(std::int64_t start_cell, double theta0, const SlicerCoefficients& k) {
    for (std::size_t i = 0; i < live_tracks_; ++i) {
      const SlicerTrack& t = *tracks_[i];
      if (t.start_cell == start_cell && t.theta0 == theta0) return t;
    }
    SlicerTrack& t = next_track();
    fill_slicer_track(t, cells, start_cell, theta0, k);
    return t;
  }
  // Builds, side by side, the tracks from start_cell for those of `theta0` not built yet
  // (receivers about to hear this transmission; track() then finds them).
  void prepare_tracks(std::int64_t start_cell, std::span<const double> theta0,
                      const SlicerCoefficients& k) {
    todo_.clear();
    for (const double th : theta0) {
      bool have = std::find(todo_.begin(), todo_.end(), th) != todo_.end();
      for (std::size_t i = 0; i < live_tracks_ && !have; ++i)
        have = tracks_[i]->start_cell == start_cell && tracks_[i]->theta0 == th;
      if (!have) todo_.push_back(th);
    }
    if (todo_.size() < 2) return;  // nothing to overlap: track() builds it when asked
    out_.clear();
    for (std::size_t i = 0; i < todo_.size(); ++i) out_.push_back(&next_track());
    make_slicer_tracks(cells, start_cell, todo_, k, out_);
  }
  const CleanLock& clean_lock(std::int64_t locked, const FramingParams& f) {
    for (const auto& l : locks_)
      if (l.locked == locked) return l;
    if (bytes_known() && locked % 10 == 0)
      return locks_.emplace_back(find_clean_som_in_bytes(wire, locked, f));
    return locks_.emplace_back(find_clean_som(cells, locked, f));
  }
  const CleanTail& clean_tail(std::int64_t som_cell, const FramingParams& f) {
    for (std::size_t i = 0; i < live_tails_; ++i)
      if (tails_[i]->som_cell == som_cell) return *tails_[i];
    if (live_tails_ == tails_.size()) tails_.push_back(std::make_unique<CleanTail>(&f));
    CleanTail& t = *tails_[live_tails_++];
    if (bytes_known() && som_cell % 10 == 0) {
      build_clean_tail_from_bytes(t, wire, som_cell, f);
    } else {
      build_clean_tail_into(t, cells, som_cell, f);
    }
    return t;
  }
  // Empties the transmission for reuse by the channel (Channel::start_transmission): what
  // was derived from its cells is dropped, the storage of cells, tracks and tails is kept
  // (no receiver refers to a transmission once its carrier has stopped).
  void recycle() {
    cells.clear();
    wire.clear();
    live_tracks_ = 0;
    live_tails_ = 0;
    locks_.clear();
  }

 private:
  bool bytes_known() const { return !wire.empty() && cells.size() == 10 * wire.size(); }
  SlicerTrack& next_track() {
    if (live_tracks_ == tracks_.size()) tracks_.push_back(std::make_unique<SlicerTrack>());
    return *tracks_[live_tracks_++];
  }
  // Slots [0, live_) are this transmission's; the rest are storage from earlier ones.
  std::vector<std::unique_ptr<SlicerTrack>> tracks_;
  std::size_t live_tracks_ = 0;
  std::vector<std::unique_ptr<CleanTail>> tails_;
  std::size_t live_tails_ = 0;
  std::deque<CleanLock> locks_;  // stable references
  std::vector<double> todo_;
  std::vector<SlicerTrack*> out_;
};

}  // namespace gremlins::phy
