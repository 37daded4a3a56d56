#include "behavior/gait_table.hpp"

#include <cctype>

namespace gremlins::behavior {

bool parse_condition(const std::string& text, GaitCondition& out) {
  std::size_t i = 0;
  int robot = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    robot = robot * 10 + (text[i++] - '0');
    if (robot > kMaxChainRobots) return false;  // before it could overflow
  }
  if (i == 0 || robot < 1 || i + 4 != text.size()) return false;
  const char s = text[i];
  if ((s != 'F' && s != 'S') || text[i + 1] != '(' || text[i + 3] != ')') return false;
  if (text[i + 2] != '0' && text[i + 2] != '1') return false;
  out.robot = robot;
  out.sensor = s == 'F' ? GaitSensor::front_bumper : GaitSensor::stair_switch;
  out.actuated = text[i + 2] == '1';
  return true;
}

std::string format_condition(const GaitCondition& c) {
  return std::to_string(c.robot) + (c.sensor == GaitSensor::front_bumper ? "F(" : "S(") +
         (c.actuated ? "1)" : "0)");
}

std::string validate(const GaitTable& t) {
  if (t.robots < 1) return "a table needs at least one robot";
  if (t.robots > kMaxChainRobots)
    return "a table may have at most " + std::to_string(kMaxChainRobots) + " robots";
  if (t.states.empty()) return "a table needs at least one state";
  const int n = static_cast<int>(t.states.size());
  for (int s = 0; s < n; ++s) {
    const auto& st = t.states[static_cast<std::size_t>(s)];
    const std::string where = "state " + std::to_string(s) + ": ";
    if (static_cast<int>(st.lifts.size()) != t.robots)
      return where + "has " + std::to_string(st.lifts.size()) + " lift entries, expected " +
             std::to_string(t.robots);
    for (const auto& c : st.transitions) {
      if (c.robot < 1 || c.robot > t.robots)
        return where + "condition " + format_condition(c) + " names a robot not in the chain";
      if (c.next < 0 || c.next >= n) return where + "transition to a state that does not exist";
    }
    if (st.else_next >= n) return where + "else-branch to a state that does not exist";
    if (!st.done && st.transitions.empty() && st.else_next < 0)
      return where + "no transition and not a done state";
  }
  return "";
}

namespace {
GaitState row(std::vector<bool> lifts, bool fwd, std::vector<std::pair<const char*, int>> tr,
              int else_next = -1, bool done = false) {
  GaitState s;
  s.lifts = std::move(lifts);
  s.forward = fwd;
  for (const auto& [text, next] : tr) {
    GaitCondition c;
    parse_condition(text, c);
    c.next = next;
    s.transitions.push_back(c);
  }
  s.else_next = else_next;
  s.done = done;
  return s;
}
}  // namespace

GaitTable table_5_1_printed() {
  GaitTable t;
  t.name = "table-5.1-printed";
  t.robots = 3;
  t.states = {
      row({0, 0, 0}, false, {{"1F(1)", 1}}),   row({1, 0, 0}, false, {{"1S(1)", 2}}),
      row({0, 1, 0}, true, {{"2S(1)", 3}}),    row({1, 1, 0}, false, {{"1F(0)", 4}}),
      row({1, 0, 1}, true, {{"1S(1)", 5}}),    row({0, 1, 1}, true, {{"3S(0)", 6}}),
      row({0, 1, 0}, true, {{"1S(1)", 2}}, 7), row({0, 0, 1}, true, {{"3S(1)", 8}}),
      row({0, 0, 0}, true, {}, -1, true),
  };
  return t;
}

GaitTable table_5_1_adapted() {
  GaitTable t = table_5_1_printed();
  t.name = "table-5.1-adapted";
  t.states[0].forward = true;                                           // drive to the first riser
  t.states[5].transitions[0] = {2, GaitSensor::stair_switch, true, 6};  // 2S(1), not 3S(0)
  t.states[6].transitions[0] = {1, GaitSensor::front_bumper, true, 2};  // 1F(1), not 1S(1)
  return t;
}

GaitTable table_5_1() {
  GaitTable t = table_5_1_adapted();
  t.name = "table-5.1";
  return t;
}

GaitTable generate_single_leg_gait(int n) {
  GaitTable t;
  t.name = "single-leg-" + std::to_string(n);
  t.robots = n;
  const std::vector<bool> none(static_cast<std::size_t>(n), false);
  GaitState drive;
  drive.lifts = none;
  drive.forward = true;
  for (int k = 1; k <= n; ++k) drive.transitions.push_back({k, GaitSensor::front_bumper, true, k});
  drive.else_next = n + 1;
  t.states.push_back(drive);
  for (int k = 1; k <= n; ++k) {
    GaitState raise;
    raise.lifts = none;
    raise.lifts[static_cast<std::size_t>(k - 1)] = true;
    raise.transitions.push_back({k, GaitSensor::stair_switch, true, 0});
    t.states.push_back(raise);
  }
  GaitState done;
  done.lifts = none;
  done.done = true;
  t.states.push_back(done);
  return t;
}

GaitTable generate_travelling_wave_gait(int n) {
  GaitTable t;
  t.name = "wave-" + std::to_string(n);
  t.robots = n;
  // Classes: 1 = odd robots, 0 = even robots (a tread is two pitches, so robots of one
  // class meet risers together). States: 0 drive to the first contact; 1 + c "lower"
  // (all lifts retracted, stopped: the raised class lands) before class c rises; 3 + c
  // "wave" (class c extended, driving); 5 done.
  const int lower[2] = {2, 1}, wave[2] = {4, 3}, done = 5;
  const auto cls = [](int k) { return k % 2; };
  const auto lifts = [n](int c) {
    std::vector<bool> v(static_cast<std::size_t>(n), false);
    for (int k = 1; k <= n; ++k) v[static_cast<std::size_t>(k - 1)] = c >= 0 && k % 2 == c;
    return v;
  };
  t.states.resize(6);
  auto& drive = t.states[0];
  drive.lifts = lifts(-1);
  drive.forward = true;
  for (int k = 1; k <= n; ++k)
    drive.transitions.push_back({k, GaitSensor::front_bumper, true, lower[cls(k)]});
  drive.else_next = done;
  for (int c : {1, 0}) {
    auto& low = t.states[static_cast<std::size_t>(lower[c])];
    low.lifts = lifts(-1);
    low.forward = false;
    for (int k = 1; k <= n; ++k)
      if (cls(k) == c) low.transitions.push_back({k, GaitSensor::front_bumper, true, wave[c]});
    low.else_next = wave[c];  // stopped: taken once settled if no class-c bumper is pressed
    auto& w = t.states[static_cast<std::size_t>(wave[c])];
    w.lifts = lifts(c);
    w.forward = true;
    for (int k = 1; k <= n; ++k)
      if (cls(k) != c) w.transitions.push_back({k, GaitSensor::front_bumper, true, lower[1 - c]});
    w.else_next = done;
  }
  auto& end = t.states[done];
  end.lifts = lifts(-1);
  end.forward = true;
  end.done = true;
  return t;
}

}  // namespace gremlins::behavior
