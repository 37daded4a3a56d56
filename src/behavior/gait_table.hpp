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

// The travelling square wave for a chain of n robots (thesis 5.3.4: "a travelling square
// wave that meshes mechanically with the staircase"; name "wave-N"). The pitch is half a
// tread, so robots two apart (one class: the odd robots, or the even ones) meet risers
// together; the wave raises one class while the other stands. States:
//   0 drive (all retracted, forward): kF(1) -> "lower" of k's class;
//   1 / 2 "lower" before the odd / even class rises (all retracted, stopped: the raised
//     class lands on the tread it has cleared): a bumper of that class -> its "wave";
//     else (settled, none pressed) -> its "wave" too;
//   3 / 4 "wave" (odd / even class extended, forward): a bumper of the other class ->
//     the other class's "lower"; else (no riser for else_after_m, or blocked) -> done;
//   5 done (all retracted).
// Lowering before raising means no lift ever extends while a neighbour retracts, the
// motion the thesis (7.3) found stalls the lift motors. Only the bumpers condition the
// transitions; the stair switches are not needed, because a raised robot is lowered only
// after the other class has met its risers, a pitch (half a tread) later, when it is over
// the tread. n = 1 cannot climb (no neighbour carries a raised robot). It is not table
// 5.1 at n = 3 (that table overlaps opposed lift motions, see docs/robot.md).
GaitTable generate_travelling_wave_gait(int n);
GaitTable generate_travelling_wave_gait(int n);

}  // namespace gremlins::behavior
