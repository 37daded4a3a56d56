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
  // Builds, side by side, the tracks from start_cell for those of `theta0` not built yet
  // (receivers about to hear this transmission; track() then finds them).
  void prepare_tracks(std::int64_t start_cell, std::span<const double> theta0,
                      const SlicerCoefficients& k) {
    std::vector<double> todo;
    for (const double th : theta0) {
      bool have = std::find(todo.begin(), todo.end(), th) != todo.end();
      for (const auto& t : tracks_) have = have || (t->start_cell == start_cell && t->theta0 == th);
      if (!have) todo.push_back(th);
    }
    if (todo.size() < 2) return;  // nothing to overlap: track() builds it when asked
    std::vector<SlicerTrack*> out;
    for (std::size_t i = 0; i < todo.size(); ++i) {
      tracks_.push_back(std::make_unique<SlicerTrack>());
      out.push_back(tracks_.back().get());
    }
    make_slicer_tracks(cells, start_cell, todo, k, out);
  }
  const CleanLock& clean_lock(std::int64_t locked, const FramingParams& f) {
    for (const auto& l : locks_)
      if (l.locked == locked) return l;
    return locks_.emplace_back(find_clean_som(cells, locked, f));
  }
  const CleanTail& clean_tail(std::int64_t som_cell, const FramingParams& f) {
    for (const auto& c : tails_)
      if (c->som_cell == som_cell) return *c;
    tails_.push_back(std::make_unique<CleanTail>(build_clean_tail(cells, som_cell, f)));
    return *tails_.back();
  }

 private:
  std::vector<std::unique_ptr<SlicerTrack>> tracks_;
  std::vector<std::unique_ptr<CleanTail>> tails_;
  std::deque<CleanLock> locks_;  // stable references
};

}  // namespace gremlins::phy
