#include "phy/uart_receiver.hpp"

#include <cmath>

namespace gremlins::phy {

Ps uart_tick_ps(double bit_rate_bps, double clock_offset_ppm) {
  return static_cast<Ps>(
      std::llround(1e12 / bit_rate_bps / 16.0 / (1.0 + clock_offset_ppm * 1e-6)));
}

}  // namespace gremlins::phy
