#pragma once
// Gait control tables (thesis section 5.3.4, table 5.1; after Yim's PolyBot tables).
//
// Each state gives every robot's lift target (true = extended, false = retracted), whether
// the chain drives forward, and sensor-conditioned transitions written as in the thesis:
// "1F(1)" = robot 1's front kicking-plate bumper actuated, "3S(0)" = robot 3's base-tier
// stair switch open. Robots are numbered from 1 at the front of the chain.
//
// Executor semantics (gait_executor.hpp): on entering a state the lifts are driven to their
// targets (each runs to its opto limit switch) and the drive is switched on or off. The
// transitions are evaluated when every lift has reached its limit ("settled"), and again
// at every sensor change after that; the first true transition is taken. The optional
// else-branch (`else_next`) is taken when, after settling, no transition is true and the
// chain has either driven `else_after_m` further or cannot move. A `done` state ends the
// climb once settled.

#include <string>
#include <vector>

namespace gremlins::behavior {

// The longest chain a table may describe. It bounds the memory a configuration can ask
// for and keeps robot numbers in "kF(1)" far from int overflow.
inline constexpr int kMaxChainRobots = 1000;

enum class GaitSensor { front_bumper, stair_switch };

struct GaitCondition {
  int robot = 1;  // 1-based
  GaitSensor sensor = GaitSensor::front_bumper;
  bool actuated = true;
  int next = 0;
};

struct GaitState {
  std::vector<bool> lifts;
  bool forward = false;
  std::vector<GaitCondition> transitions;
  int else_next = -1;
  double else_after_m = 0.25;
  bool done = false;
};

struct GaitTable {
  std::string name;
  int robots = 0;
  std::vector<GaitState> states;
};

// Parses "1F(1)" / "3S(0)"; returns false if malformed or if the robot number is not in
// [1, kMaxChainRobots] (however many digits it has).
bool parse_condition(const std::string& text, GaitCondition& out);
std::string format_condition(const GaitCondition& c);
// Empty if valid, else what is wrong (robot numbers, next-state indices, lift columns).
std::string validate(const GaitTable& t);

// Table 5.1 exactly as printed in the thesis (name "table-5.1-printed"): state 0 does
// not drive, state 5 waits for 3S(0), state 6 loops back on 1S(1). On our sensor
// definitions it does not climb: state 0's 1F(1) can never become true without driving
// to the first riser, so the chain waits there until the state watchdog ends the trial
// (gait_table_test, climb_trial_test show it).
GaitTable table_5_1_printed();

// Table 5.1 as run on our chain kinematics (name "table-5.1-adapted"; the name
// "table-5.1" that experiment files use selects it too). States, lift columns and
// transition structure are the thesis's; three entries differ (docs/robot.md, "Table
// 5.1"): state 0 drives forward (the thesis column says 0, but 1F(1) can only become true
// by driving the 10 cm to the first riser); state 5 waits for 2S(1) instead of 3S(0), and
// state 6 loops back on 1F(1) instead of 1S(1) (our sensors' meanings, see chain model).
GaitTable table_5_1_adapted();
// The same table under its historical name "table-5.1".
GaitTable table_5_1();

// A table for a chain of n >= 1 robots: the single-leg wave. One drive state (all lifts
// retracted, forward) with a transition kF(1) -> "raise k" for every robot k; "raise k"
// (only k extended, stopped) returns on kS(1) to the drive state, where k lowers onto the
// tread it has cleared. The drive state's else-branch (no riser met for else_after_m)
// leads to the done state.
GaitTable generate_single_leg_gait(int n);

// The travelling square wave for a chain of n >= 1 robots (thesis 5.3.4: "a travelling
// square wave that meshes mechanically with the staircase"; name "wave-N"), derived from
// table 5.1: for n = 3 it is table_5_1_adapted() state for state, condition for
// condition (gait_table_test compares them entry by entry). The pitch is half a tread, so
// robots two apart meet risers together; the wave raises one such class while the other
// stands. Table 5.1's robots 1, 2, 3 play three roles: the wave front r (robot 1), its
// neighbour r + 1 (robot 2, the other class) and the rear robot n (robot 3). States:
//   0 approach (all retracted, forward): 1F(1) -> 1;
//   1 front up (robot 1 extended, stopped): 1S(1) -> the first block;
//   one block of five states per wave front r = 1, 3, 5, ... with r + 1 <= n, in which
//   robots ahead of r (already on the top tread) stay retracted, and with A = {r, r + 2,
//   ...} and B = {r + 1, r + 3, ...}:
//     b+0 B extended, forward: (r+1)S(1) -> b+1;
//     b+1 r and B extended, stopped (r rises ahead of its riser): rF(0) -> b+2;
//     b+2 A extended, forward: rS(1) -> b+3;
//     b+3 B extended, and robot r + 2 if it is the rear robot (it lands a pitch later, as
//         robot 3 does in table 5.1's state 5), forward: (r+1)S(1) -> b+4;
//     b+4 B extended, forward: rF(1) (r meets the next riser) -> b+0; else (r is on the
//         top tread: no riser within else_after_m, or the chain is blocked behind it) ->
//         the next block, whose front is r + 2;
//   rear (robot n extended, forward): nS(1) -> done;
//   done (all retracted).
// The conditions come from the bumpers and stair switches of the front, its neighbour
// and the rear robot only; the other robots follow their class, in step with them
// because the pitch meshes with the treads. Unlike the earlier class-alternating wave it
// moves opposed lifts at once (b+2 retracts B while A extends, as table 5.1's state 4
// retracts robot 2 while robot 3 extends), which costs the lift motors the
// opposed-motion load (thesis 7.3). n = 1 cannot climb (no neighbour carries a raised
// robot). A staircase needs at least 2 stairs (as for table 5.1).
GaitTable generate_travelling_wave_gait(int n);

}  // namespace gremlins::behavior
