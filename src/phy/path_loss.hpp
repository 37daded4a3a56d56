#pragma once
// Positions on the floor and the log-distance path-loss model (thesis section 4.2 names
// the 315 MHz ASK link; the model and its parameters are in params.hpp).
//   PL(d) = PL(d0) + 10 n log10(d / d0)  for d > d0,   PL(d0) for d <= d0   [dB]
//   P_rx  = P_tx - PL(d)                                                    [dBm]
//   SNR   = P_rx - noise floor                                              [dB]
// A receiver hears a transmission (as carrier and as interference) iff P_rx >=
// sensitivity; below it the transmission does not exist for that receiver.

#include "phy/params.hpp"

namespace gremlins::phy {

struct Position {
  double x_m = 0;
  double y_m = 0;
};

double distance_m(Position a, Position b);
double path_loss_db(const RadioParams& r, double d_m);
double received_power_dbm(const RadioParams& r, double d_m);
double snr_db(const RadioParams& r, double d_m);
// Distance at which the SNR equals snr (>= reference distance).
double distance_for_snr_db(const RadioParams& r, double snr);
// Largest distance at which the sensitivity is met.
double range_m(const RadioParams& r);

}  // namespace gremlins::phy
