#include "behavior/gait_table.hpp"

#include <gtest/gtest.h>

namespace gremlins::behavior {
namespace {

TEST(GaitTable, ParsesThesisConditionNotation) {
  GaitCondition c;
  ASSERT_TRUE(parse_condition("3S(0)", c));
  EXPECT_EQ(c.robot, 3);
  EXPECT_EQ(c.sensor, GaitSensor::stair_switch);
  EXPECT_FALSE(c.actuated);
  ASSERT_TRUE(parse_condition("12F(1)", c));
  EXPECT_EQ(c.robot, 12);
  EXPECT_EQ(format_condition(c), "12F(1)");
  for (const char* bad : {"", "F(1)", "1X(1)", "1F(2)", "1F1", "0F(1)", "1F(1)x"})
    EXPECT_FALSE(parse_condition(bad, c)) << bad;
}

TEST(GaitTable, Table51KeepsTheThesisColumns) {
  const auto t = table_5_1();
  EXPECT_EQ(validate(t), "");
  ASSERT_EQ(t.states.size(), 9u);
  const bool lifts[9][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 1},
                            {0, 1, 1}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
  const bool fwd[9] = {1, 0, 1, 0, 1, 1, 1, 1, 1};  // state 0: 1 (see gait_table.hpp)
  for (int s = 0; s < 9; ++s) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(t.states[s].lifts[k], lifts[s][k]) << s << "," << k;
    EXPECT_EQ(t.states[s].forward, fwd[s]) << s;
  }
  EXPECT_EQ(format_condition(t.states[3].transitions[0]), "1F(0)");
  EXPECT_EQ(t.states[6].transitions[0].next, 2);  // the climbing loop
  EXPECT_EQ(t.states[6].else_next, 7);            // and its way out at the top
  EXPECT_TRUE(t.states[8].done);
}

TEST(GaitTable, PrintedTableIsAsInTheThesisAndAdaptedDiffersInThreeEntries) {
  const auto printed = table_5_1_printed();
  const auto adapted = table_5_1_adapted();
  EXPECT_EQ(validate(printed), "");
  EXPECT_EQ(printed.name, "table-5.1-printed");
  EXPECT_EQ(adapted.name, "table-5.1-adapted");
  // The thesis's rows: forward column 0,0,1,0,1,1,1,1,1 and its conditions.
  const bool fwd[9] = {0, 0, 1, 0, 1, 1, 1, 1, 1};
  const char* cond[8] = {"1F(1)", "1S(1)", "2S(1)", "1F(0)", "1S(1)", "3S(0)", "1S(1)", "3S(1)"};
  ASSERT_EQ(printed.states.size(), 9u);
  for (int s = 0; s < 9; ++s) EXPECT_EQ(printed.states[s].forward, fwd[s]) << s;
  for (int s = 0; s < 8; ++s) {
    ASSERT_EQ(printed.states[s].transitions.size(), 1u);
    EXPECT_EQ(format_condition(printed.states[s].transitions[0]), cond[s]) << s;
    EXPECT_EQ(printed.states[s].transitions[0].next, s == 6 ? 2 : s + 1) << s;
  }
  EXPECT_EQ(printed.states[6].else_next, 7);
  // Adapted: the same lift columns everywhere, and exactly three entries changed.
  int changed = 0;
  for (std::size_t s = 0; s < 9; ++s) {
    EXPECT_EQ(printed.states[s].lifts, adapted.states[s].lifts) << s;
    changed += printed.states[s].forward != adapted.states[s].forward;
    changed += printed.states[s].else_next != adapted.states[s].else_next;
    if (s < 8)
      changed += format_condition(printed.states[s].transitions[0]) !=
                 format_condition(adapted.states[s].transitions[0]);
  }
  EXPECT_EQ(changed, 3);
  EXPECT_TRUE(adapted.states[0].forward);
  EXPECT_EQ(format_condition(adapted.states[5].transitions[0]), "2S(1)");
  EXPECT_EQ(format_condition(adapted.states[6].transitions[0]), "1F(1)");
  // The historical name is the adapted table.
  EXPECT_EQ(table_5_1().name, "table-5.1");
  EXPECT_EQ(format_condition(table_5_1().states[5].transitions[0]), "2S(1)");
}

TEST(GaitTable, ValidateNamesTheProblem) {
  auto t = table_5_1();
  t.states[2].transitions[0].robot = 4;
  EXPECT_NE(validate(t).find("state 2"), std::string::npos);
  t = table_5_1();
  t.states[1].lifts.pop_back();
  EXPECT_NE(validate(t).find("lift entries"), std::string::npos);
  t = table_5_1();
  t.states[4].transitions[0].next = 42;
  EXPECT_NE(validate(t).find("does not exist"), std::string::npos);
}

TEST(GaitTable, GeneratorScalesToLongChains) {
  for (int n : {1, 3, 10}) {
    const auto t = generate_single_leg_gait(n);
    EXPECT_EQ(validate(t), "") << n;
    EXPECT_EQ(t.robots, n);
    EXPECT_EQ(t.states.size(), static_cast<std::size_t>(n + 2));
    EXPECT_EQ(t.states[0].transitions.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(t.states.back().done);
  }
}

void expect_same_table(const GaitTable& a, const GaitTable& b) {
  ASSERT_EQ(a.robots, b.robots);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t s = 0; s < a.states.size(); ++s) {
    const auto &x = a.states[s], &y = b.states[s];
    EXPECT_EQ(x.lifts, y.lifts) << "state " << s;
    EXPECT_EQ(x.forward, y.forward) << "state " << s;
    EXPECT_EQ(x.else_next, y.else_next) << "state " << s;
    EXPECT_EQ(x.else_after_m, y.else_after_m) << "state " << s;
    EXPECT_EQ(x.done, y.done) << "state " << s;
    ASSERT_EQ(x.transitions.size(), y.transitions.size()) << "state " << s;
    for (std::size_t c = 0; c < x.transitions.size(); ++c) {
      EXPECT_EQ(format_condition(x.transitions[c]), format_condition(y.transitions[c]))
          << "state " << s << ", condition " << c;
      EXPECT_EQ(x.transitions[c].next, y.transitions[c].next) << "state " << s;
    }
  }
}

TEST(GaitTable, TravellingWaveOfThreeIsTheAdaptedTable51) {
  expect_same_table(generate_travelling_wave_gait(3), table_5_1_adapted());
}

TEST(GaitTable, TravellingWaveHasOneBlockPerWaveFrontAndRaisesWholeClasses) {
  for (int n : {1, 2, 3, 4, 5, 50, 51, kMaxChainRobots}) {
    const auto t = generate_travelling_wave_gait(n);
    ASSERT_EQ(validate(t), "") << n;
    EXPECT_EQ(t.name, "wave-" + std::to_string(n));
    const int blocks = n / 2;
    ASSERT_EQ(t.states.size(), static_cast<std::size_t>(2 + 5 * blocks + 2)) << n;
    EXPECT_TRUE(t.states.back().done);
    for (std::size_t s = 0; s + 1 < t.states.size(); ++s)
      EXPECT_EQ(t.states[s].transitions.size(), 1u) << n << ", state " << s;
    const auto up = [&](std::size_t s, int k) { return t.states[s].lifts[std::size_t(k - 1)]; };
    for (int b = 0; b < blocks; ++b) {
      const int r = 2 * b + 1;
      const auto first = static_cast<std::size_t>(2 + 5 * b);
      for (std::size_t s = first; s < first + 5; ++s)
        for (int k = 1; k < r; ++k) EXPECT_FALSE(up(s, k)) << n << ": on the top already";
      // The climbing states raise one class whole: robots a tread apart meet risers
      // together.
      for (int k = r; k <= n; ++k) {
        EXPECT_EQ(up(first, k), (k - r) % 2 == 1) << n << ", robot " << k;      // r + 1's class
        EXPECT_EQ(up(first + 2, k), (k - r) % 2 == 0) << n << ", robot " << k;  // r's class
        EXPECT_EQ(up(first + 4, k), (k - r) % 2 == 1) << n << ", robot " << k;
      }
      // The loop: back while r meets risers, on to the next front at the top.
      EXPECT_EQ(format_condition(t.states[first + 4].transitions[0]), std::to_string(r) + "F(1)");
      EXPECT_EQ(t.states[first + 4].transitions[0].next, static_cast<int>(first));
      EXPECT_EQ(t.states[first + 4].else_next, static_cast<int>(first + 5));
    }
    // The rear robot crosses the top riser last.
    const auto& rear = t.states[t.states.size() - 2];
    EXPECT_EQ(format_condition(rear.transitions[0]), std::to_string(n) + "S(1)");
  }
}

}  // namespace
}  // namespace gremlins::behavior
