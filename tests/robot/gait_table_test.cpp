#include "robot/gait_table.hpp"

#include <gtest/gtest.h>

namespace gremlins::robot {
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

}  // namespace
}  // namespace gremlins::robot
