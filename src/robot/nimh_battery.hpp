#pragma once
// NiMH battery pack, the generic model of Tremblay, Dessaint and Dekkiche (IEEE VPPC 2007,
// "A generic battery model for the dynamic simulation of hybrid electric vehicles"):
//
//   E(q) = E0 - K Q / (Q - q) + A exp(-B q)     open-circuit voltage per cell [V]
//   V    = cells * (E(q) - R i)                 terminal voltage of the pack [V]
//   dq/dt = i / 3600                            charge drawn [Ah], i in A (>0 discharging)
//
// E0 constant voltage, K polarisation voltage, Q maximum capacity [Ah], A amplitude and
// B inverse time constant [1/Ah] of the exponential zone, R internal resistance per cell.
// Defaults: the paper's NiMH cell (1.2 V 6.5 Ah: E0 1.2848 V, R 4.6 mOhm, K 0.01875 V,
// A 0.144 V, B 2.3077 /Ah, Q 7 Ah) rescaled to a 6-cell 7.2 V pack of 350 mAh cells (the
// voltages are per chemistry and stay; Q scales by 0.35/6.5, B and R by 6.5/0.35).
// The thesis gives no battery data (section 6.3.1: "a rechargeable battery pack").

namespace gremlins::robot {

struct BatteryParams {
  double cells = 6;                 // cells in series
  double e0_v = 1.2848;             // E0 per cell
  double polarization_v = 0.01875;  // K per cell
  double capacity_ah = 0.377;       // Q (maximum capacity, 7/6.5 of the 0.35 Ah rating)
  double exp_amplitude_v = 0.144;   // A per cell
  double exp_rate_per_ah = 42.86;   // B
  double resistance_ohm = 0.0854;   // R per cell
};

class NimhBattery {
 public:
  explicit NimhBattery(BatteryParams p = {}) : p_(p) {}
  const BatteryParams& params() const { return p_; }
  // Open-circuit voltage of the pack after drawing q [Ah]. q is clamped to 0.999 Q so the
  // model stays finite; the brown-out threshold is reached well before.
  double open_circuit_v(double q) const;
  double terminal_v(double q, double current_a) const;
  double pack_resistance_ohm() const { return p_.cells * p_.resistance_ohm; }
  // Closed-form constant-current discharge: terminal voltage at time t [s] from q0 [Ah].
  // Written out from the equations above, not through terminal_v(), so that comparing the
  // two (and CVODE's integration of dq/dt) is a check rather than a tautology.
  double constant_current_v(double q0, double current_a, double t_s) const;

 private:
  BatteryParams p_;
};

}  // namespace gremlins::robot
