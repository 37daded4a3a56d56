#pragma once
// The injected faults of a climbing trial (appendix C's mechanical and sensor failures)
// as hazards on the events that can trigger them: FaultParams gives each hazard's
// probability per event, ClimbFaults draws them.
//
// Streams: robot k's hazards draw from "<prefix>robot/<k>/faults", the chain's coupling
// from "<prefix>chain/faults". A hazard draws only when its event happens, with randomize
// on and its probability above 0, so switching one hazard off (or on) leaves the draws of
// the others where they were. The trial calls these at its events in the order they
// occur; that order is the draw order.

#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "des/random_streams.hpp"

namespace gremlins::mission {

// Each hazard's probability per event is scale x its value (`scale` = 0 switches every hazard
// off, 1 is the calibration); configurations are checked so that scale x value <= 1.
struct FaultParams {
  double scale = 1.0;
  double bumper_snag_per_contact = 0.0;
  double lift_jam_per_move = 0.0;
  double shaft_coupling_per_move = 0.0;
  double opto_miss_per_limit = 0.0;
  double stair_switch_stuck_per_event = 0.0;
  double coupling_disengage_per_drive = 0.0;
  double coupling_window_s = 10.0;  // a disengaging coupling lets go within this time
};

// The opportunities a climb gave the hazards (counted whether or not the hazards are on):
// its exposure.
struct ClimbExposure {
  long riser_contacts = 0;  // bumper_snag_per_contact
  long lift_moves = 0;      // lift_jam_per_move, shaft_coupling_per_move
  long limit_events = 0;    // opto_miss_per_limit
  long switch_events = 0;   // stair_switch_stuck_per_event (F/S changes while not stuck)
  long drive_starts = 0;    // coupling_disengage_per_drive
};

class ClimbFaults {
 public:
  // randomize = false: no hazard ever strikes, and nothing is drawn.
  ClimbFaults(const FaultParams& p, bool randomize, std::size_t robots,
              const des::RandomStreams& streams, const std::string& prefix);

  // Robot k's (0-based) front bumper meets a riser: it catches there.
  bool bumper_snags(std::size_t k);

  // A fault that strikes a lift move: a jam, or else a failed shaft coupling, once the
  // nut has covered `fraction` of the move's remaining travel.
  struct LiftFault {
    bool jam = false;  // false: the shaft coupling
    double fraction = 0;
  };
  // Robot k's lift starts a move. Draws the jam, then the shaft coupling, then (if either
  // struck) the fraction, uniform in [0.05, 0.95].
  std::optional<LiftFault> lift_move(std::size_t k);

  // Robot k's lift reaches the limit it was moving to: the opto does not trigger.
  bool opto_misses(std::size_t k);

  // A sensor of robot k changes: the stair switch sticks at its values from before.
  bool switch_sticks(std::size_t k);

  // The chain starts to drive forward: the coupling disengages this many seconds later,
  // uniform in [0, coupling_window_s).
  std::optional<double> coupling_disengages_after_s();

  const ClimbExposure& exposure() const { return exposure_; }

 private:
  bool draw(std::mt19937_64& rng, double p);

  FaultParams p_;
  bool randomize_;
  ClimbExposure exposure_;
  std::vector<std::mt19937_64> robot_rng_;
  std::mt19937_64 chain_rng_;
};

}  // namespace gremlins::mission
