#include "phy/path_loss.hpp"

#include <algorithm>
#include <cmath>

namespace gremlins::phy {

double distance_m(Position a, Position b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

double path_loss_db(const RadioParams& r, double d_m) {
  const double d = std::max(d_m, r.reference_distance_m);
  return r.reference_loss_db + 10.0 * r.path_loss_exponent * std::log10(d / r.reference_distance_m);
}

double received_power_dbm(const RadioParams& r, double d_m) {
  return r.tx_power_dbm - path_loss_db(r, d_m);
}

double snr_db(const RadioParams& r, double d_m) {
  return received_power_dbm(r, d_m) - r.noise_floor_dbm;
}

double distance_for_snr_db(const RadioParams& r, double snr) {
  const double pl = r.tx_power_dbm - r.noise_floor_dbm - snr;
  const double x = (pl - r.reference_loss_db) / (10.0 * r.path_loss_exponent);
  return r.reference_distance_m * std::pow(10.0, std::max(x, 0.0));
}

double range_m(const RadioParams& r) {
  return distance_for_snr_db(r, r.sensitivity_dbm - r.noise_floor_dbm);
}

}  // namespace gremlins::phy
