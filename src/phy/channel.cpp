#include "phy/channel.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

#include "phy/priorities.hpp"
#include "phy/transceiver.hpp"

namespace gremlins::phy {

Channel::Channel(des::Simulator& sim, PhyParams params, const des::RandomStreams& streams)
    : sim_(sim), checkpoint_park_(sim.make_park()), params_(std::move(params)), streams_(streams) {
  bit_ps_ = static_cast<Ps>(std::llround(1e12 / params_.radio.bit_rate_bps));
  noise_cell_ps_ = params_.slicer.noise_cell_s > 0
                       ? static_cast<Ps>(std::llround(params_.slicer.noise_cell_s * 1e12))
                       : bit_ps_;
  // Configurations are checked at resolve time (sim/experiments/phy_params.cpp); this
  // keeps a direct caller from dividing by zero or decoding one cell per picosecond.
  noise_cell_ps_ = std::max<Ps>(noise_cell_ps_, static_cast<Ps>(kMinNoiseCellS * 1e12));
  k_carrier_ = SlicerCoefficients::make(static_cast<double>(bit_ps_) * 1e-12,
                                        params_.slicer.time_constant_s, params_.slicer.rc);
}

Channel::~Channel() = default;

const ErrorTable& Channel::error_table(double p_dbm) {
  const RadioParams& r = params_.radio;
  double snr = p_dbm - r.noise_floor_dbm - r.detector_loss_db;
  const double step = params_.slicer.snr_step_db;
  std::uint64_t key = 0;
  if (step > 0 && std::isfinite(snr)) {
    const double k = std::round(snr / step);
    snr = k * step;
    key = static_cast<std::uint64_t>(static_cast<std::int64_t>(k));
  }
  const bool on_grid = step > 0 && std::isfinite(p_dbm);
  if (on_grid) {
    // The grid index is the key: look up before paying for the power function, first in
    // the direct-mapped front (one load where a team's few hundred link levels fit it).
    Front& f = front_[key & (kFront - 1)];
    if (f.table && f.key == key) return *f.table;
    const auto it = tables_.find(key);
    if (it != tables_.end()) {
      f = {key, it->second.get()};
      return *it->second;
    }
  }
  const double sigma = sigma_for_snr_db(snr);
  if (!on_grid) {
    key = std::bit_cast<std::uint64_t>(sigma);
    const auto it = tables_.find(key);
    if (it != tables_.end()) return *it->second;
  }
  if (tables_.size() >= kMaxTables) {
    tables_.clear();
    front_.fill({});
    ++table_generation_;
  }
  ++tables_built_;
  const ErrorTable& t = *tables_.emplace(key, std::make_unique<ErrorTable>(sigma)).first->second;
  if (on_grid) front_[key & (kFront - 1)] = {key, &t};
  return t;
}

Transceiver& Channel::add_transceiver(Position at) {
  radios_.push_back(std::make_unique<Transceiver>(*this, static_cast<int>(radios_.size()), at));
  return *radios_.back();
}

void Channel::start_transmission(Transceiver& from, std::span<const std::uint8_t> wire) {
  Flight f;
  if (spare_tx_.empty()) {
    f.tx = std::make_unique<Transmission>();
  } else {
    f.tx = std::move(spare_tx_.back());
    spare_tx_.pop_back();
  }
  if (!spare_heard_.empty()) {
    f.heard = std::move(spare_heard_.back());
    spare_heard_.pop_back();
  }
  Transmission& tx = *f.tx;
  tx.serial = next_serial_++;
  tx.sender = from.id();
  tx.from = from.position();
  tx.start_ps = to_ps(sim_.now());
  tx.cell_ps = bit_ps_;
  tx.wire.assign(wire.begin(), wire.end());
  uart_line_bits_into(wire, tx.cells);
  tx.cells.words().push_back(0);  // padding word for the UART's two-word reads
  const std::uint64_t serial = tx.serial;
  const des::Time end = ceil_time(tx.end_ps());
  flights_.push_back(std::move(f));
  Flight& fl = flights_.back();
  std::vector<double>& power = power_scratch_;
  power.clear();
  for (auto& r : radios_) {
    if (r.get() == &from) continue;
    const double p = r->power_from(tx.from);
    if (p < params_.radio.sensitivity_dbm) continue;
    fl.heard.push_back(r.get());
    power.push_back(p);
  }
  Transmission* txp = fl.tx.get();
  // The receivers for which this is the only carrier take its track from their arriving
  // threshold: build the distinct ones side by side (a receiver whose state changes before
  // its turn simply builds its own; tracks are pure functions of cells and threshold).
  theta_scratch_.clear();
  txp->in_range = static_cast<int>(fl.heard.size());
  for (Transceiver* r : fl.heard) {
    double th = 0;
    if (r->lone_arrival_theta(&th)) theta_scratch_.push_back(th);
  }
  if (theta_scratch_.size() > 1) txp->prepare_tracks(0, theta_scratch_, k_carrier_);
  for (std::size_t i = 0; i < fl.heard.size(); ++i) fl.heard[i]->carrier_start(*txp, power[i]);
  sim_.schedule_at(end, priority::carrier_stop, [this, serial] { end_transmission(serial); });
}

void Channel::end_transmission(std::uint64_t serial) {
  const auto it = std::find_if(flights_.begin(), flights_.end(),
                               [serial](const Flight& f) { return f.tx->serial == serial; });
  Flight f = std::move(*it);
  flights_.erase(it);
  for (Transceiver* r : f.heard) r->carrier_stop(*f.tx);
  const int sender = f.tx->sender;
  f.tx->recycle();
  spare_tx_.push_back(std::move(f.tx));
  f.heard.clear();
  spare_heard_.push_back(std::move(f.heard));
  radios_[static_cast<std::size_t>(sender)]->transmission_done();
}

}  // namespace gremlins::phy
