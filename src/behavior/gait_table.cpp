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
  using Set = std::vector<bool>;
  const auto set_of = [n](auto in) {
    Set v(static_cast<std::size_t>(n), false);
    for (int k = 1; k <= n; ++k) v[static_cast<std::size_t>(k - 1)] = in(k);
    return v;
  };
  const auto state = [](Set lifts, bool forward, GaitCondition c) {
    GaitState s;
    s.lifts = std::move(lifts);
    s.forward = forward;
    s.transitions.push_back(c);
    return s;
  };
  const auto F = [](int k, bool on, int next) {
    return GaitCondition{k, GaitSensor::front_bumper, on, next};
  };
  const auto S = [](int k, bool on, int next) {
    return GaitCondition{k, GaitSensor::stair_switch, on, next};
  };
  // One block of five states per wave front r = 1, 3, 5, ... that has a neighbour r + 1;
  // then the rear state and done.
  const int blocks = n / 2;
  const int rear = 2 + 5 * blocks, done = rear + 1;
  t.states.push_back(state(set_of([](int) { return false; }), true, F(1, true, 1)));
  t.states.push_back(state(set_of([](int k) { return k == 1; }), false, S(1, true, 2)));
  for (int b = 0; b < blocks; ++b) {
    const int r = 2 * b + 1, first = 2 + 5 * b;
    const auto odd = [r](int k) { return k >= r && (k - r) % 2 == 0; };  // r's class
    const auto even = [r](int k) { return k > r && (k - r) % 2 == 1; };  // r + 1's class
    t.states.push_back(state(set_of(even), true, S(r + 1, true, first + 1)));
    t.states.push_back(
        state(set_of([&](int k) { return k == r || even(k); }), false, F(r, false, first + 2)));
    t.states.push_back(state(set_of(odd), true, S(r, true, first + 3)));
    t.states.push_back(state(set_of([&](int k) { return even(k) || (k == r + 2 && k == n); }), true,
                             S(r + 1, true, first + 4)));
    GaitState loop = state(set_of(even), true, F(r, true, first));
    loop.else_next = first + 5;  // the next block's first state, or the rear state
    t.states.push_back(loop);
  }
  t.states.push_back(state(set_of([n](int k) { return k == n; }), true, S(n, true, done)));
  GaitState end;
  end.lifts = set_of([](int) { return false; });
  end.forward = true;
  end.done = true;
  t.states.push_back(end);
  return t;
}

}  // namespace gremlins::behavior
