#pragma once
// The shared 315 MHz on-off-keyed channel (thesis section 4.2): owns the transceivers
// and the transmissions in flight, and tells each transceiver in range when a carrier
// starts and stops. Those two moments are the only per-receiver kernel work of a
// transmission; bits are decoded in bulk by each receiver (transceiver.hpp).
//
// Range rule: a receiver hears a transmission iff its received power (path_loss.hpp) is
// at least the sensitivity. Superposition, capture and the per-bit noise are applied by
// the receiver. Transceivers live as long as the channel; their addresses are stable.

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "des/random_streams.hpp"
#include "des/simulator.hpp"
#include "phy/data_slicer.hpp"
#include "phy/params.hpp"
#include "phy/path_loss.hpp"
#include "phy/transmission.hpp"

namespace gremlins::phy {

class Transceiver;

class Channel {
 public:
  Channel(des::Simulator& sim, PhyParams params, const des::RandomStreams& streams);
  ~Channel();
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  // Adds a transceiver (powered off) with id = number added so far.
  Transceiver& add_transceiver(Position at);
  Transceiver& transceiver(int id) { return *radios_[static_cast<std::size_t>(id)]; }
  int size() const { return static_cast<int>(radios_.size()); }

  des::Simulator& sim() { return sim_; }
  const PhyParams& params() const { return params_; }
  const des::RandomStreams& streams() const { return streams_; }
  Ps bit_ps() const { return bit_ps_; }
  Ps noise_cell_ps() const { return noise_cell_ps_; }
  const SlicerCoefficients& slicer_carrier() const { return k_carrier_; }
  // The bit-error table for a carrier received at p_dbm (effective SNR = p - noise floor
  // - detector loss, rounded to slicer.snr_step_db when that is > 0). A table depends only
  // on its noise level, so one table per level serves every receiver: keyed by the grid
  // index (or by the exact sigma when snr_step_db = 0). The reference is valid until the
  // next call (at most kMaxTables are kept; beyond that the cache is emptied and refilled,
  // which changes no result: a table is a pure function of its key).
  const ErrorTable& error_table(double p_dbm);
  std::uint64_t error_tables_built() const { return tables_built_; }
  // Changes whenever the cache is emptied: a table reference obtained under the same
  // generation is still valid (receivers memoise their last table with it).
  std::uint64_t error_table_generation() const { return table_generation_; }
  static constexpr std::size_t kMaxTables = 8192;
  std::uint64_t transmissions_started() const { return next_serial_; }
  // exp(-dt / slicer.time_constant_s): how much of a slicer threshold is left after dt of
  // noise (dt in ps, tau > 0). Memoised for the last dt: the receivers of one carrier
  // usually began their noise at the same instant (the previous carrier's stop), so they
  // ask for the same dt, twice each; the value is the same exp() of the same argument.
  double relaxation(Ps dt) {
    if (dt != relax_dt_) {
      relax_dt_ = dt;
      relax_ = std::exp(-static_cast<double>(dt) * 1e-12 / params_.slicer.time_constant_s);
    }
    return relax_;
  }
  // The kernel park of the receivers' lazy noise checkpoints: one per receiver per carrier
  // stop, nearly all cancelled by the next carrier's start (des::Simulator, "Parks").
  des::ParkId checkpoint_park() const { return checkpoint_park_; }

  // Called by a transceiver: keys the 8N1 line cells of `wire` onto the channel from now.
  void start_transmission(Transceiver& from, std::span<const std::uint8_t> wire);

 private:
  struct Flight {
    std::unique_ptr<Transmission> tx;
    std::vector<Transceiver*> heard;
  };
  void end_transmission(std::uint64_t serial);

  des::Simulator& sim_;
  des::ParkId checkpoint_park_;
  PhyParams params_;
  des::RandomStreams streams_;
  Ps bit_ps_;
  Ps noise_cell_ps_;
  SlicerCoefficients k_carrier_;
  std::vector<std::unique_ptr<Transceiver>> radios_;
  std::vector<Flight> flights_;
  // Transmissions and receiver lists of flights that ended, kept for their storage: a
  // mission sends thousands of packets, each with its cells, tracks and tails.
  std::vector<std::unique_ptr<Transmission>> spare_tx_;
  std::vector<std::vector<Transceiver*>> spare_heard_;
  std::vector<double> power_scratch_;
  std::uint64_t next_serial_ = 0;
  std::unordered_map<std::uint64_t, std::unique_ptr<ErrorTable>> tables_;
  // A direct-mapped cache of tables_ by grid index (entries are dropped with the tables).
  struct Front {
    std::uint64_t key = 0;
    const ErrorTable* table = nullptr;
  };
  static constexpr std::size_t kFront = 1024;
  std::array<Front, kFront> front_{};
  std::uint64_t tables_built_ = 0;
  std::uint64_t table_generation_ = 0;
  std::vector<double> theta_scratch_;
  Ps relax_dt_ = -1;
  double relax_ = 0;
};

}  // namespace gremlins::phy
