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
// from an error-free stretch after a lock frame (clean_decode.hpp), per lock cell.

#include <cstdint>
#include <memory>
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

  Ps end_ps() const { return start_ps + static_cast<Ps>(cells.size()) * cell_ps; }
  // Carrier at time t (false outside the transmission).
  bool carrier_at(Ps t) const {
    if (t < start_ps || t >= end_ps()) return false;
    return cells.get(static_cast<std::size_t>((t - start_ps) / cell_ps));
  }
  std::int64_t cell_of(Ps t) const { return (t - start_ps) / cell_ps; }

  const SlicerTrack& track(std::int64_t start_cell, double theta0, const SlicerCoefficients& k) {
    for (const auto& t : tracks_)
      if (t->start_cell == start_cell && t->theta0 == theta0) return *t;
    tracks_.push_back(
        std::make_unique<SlicerTrack>(make_slicer_track(cells, start_cell, theta0, k)));
    return *tracks_.back();
  }
  const CleanChain& clean_chain(std::int64_t locked, const FramingParams& f) {
    for (const auto& c : chains_)
      if (c->locked == locked) return *c;
    chains_.push_back(std::make_unique<CleanChain>(build_clean_chain(cells, locked, f)));
    return *chains_.back();
  }

 private:
  std::vector<std::unique_ptr<SlicerTrack>> tracks_;
  std::vector<std::unique_ptr<CleanChain>> chains_;
};

}  // namespace gremlins::phy
