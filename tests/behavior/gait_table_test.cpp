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

TEST(GaitTable, TravellingWaveRaisesOneClassAtATimeAndNeverOpposesNeighbours) {
  for (int n : {1, 2, 3, 4, 50, kMaxChainRobots}) {
    const auto t = generate_travelling_wave_gait(n);
    ASSERT_EQ(validate(t), "") << n;
    EXPECT_EQ(t.name, "wave-" + std::to_string(n));
    ASSERT_EQ(t.states.size(), 6u);
    EXPECT_TRUE(t.states[5].done);
    for (const auto& s : t.states) {
      int up_odd = 0, up_even = 0;
      for (int k = 1; k <= n; ++k)
        if (s.lifts[static_cast<std::size_t>(k - 1)]) ++(k % 2 ? up_odd : up_even);
      EXPECT_TRUE(up_odd == 0 || up_even == 0) << n;
      // A raised class is raised whole: robots a tread apart meet risers together.
      if (up_odd) {
        EXPECT_EQ(up_odd, (n + 1) / 2);
      }
      if (up_even) {
        EXPECT_EQ(up_even, n / 2);
      }
      // Every condition is a front bumper; a raised state waits on the other class.
      for (const auto& c : s.transitions) {
        EXPECT_EQ(c.sensor, GaitSensor::front_bumper);
        EXPECT_TRUE(c.actuated);
        if (up_odd) {
          EXPECT_EQ(c.robot % 2, 0);
        }
        if (up_even) {
          EXPECT_EQ(c.robot % 2, 1);
        }
      }
    }
    // No state change makes one lift extend while a neighbour retracts (thesis 7.3: that
    // is when the lift motors stall).
    for (const auto& s : t.states) {
      std::vector<int> next;
      for (const auto& c : s.transitions) next.push_back(c.next);
      if (s.else_next >= 0) next.push_back(s.else_next);
      for (int m : next) {
        const auto& to = t.states[static_cast<std::size_t>(m)];
        bool ext = false, ret = false;
        for (int k = 0; k < n; ++k) {
          const auto i = static_cast<std::size_t>(k);
          ext = ext || (!s.lifts[i] && to.lifts[i]);
          ret = ret || (s.lifts[i] && !to.lifts[i]);
        }
        EXPECT_FALSE(ext && ret) << n;
      }
    }
  }
}

}  // namespace
}  // namespace gremlins::behavior
